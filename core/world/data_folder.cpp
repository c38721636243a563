#include "core/world/data_folder.h"

#include <fmt/format.h>

#include <algorithm>
#include <set>
#include <sstream>

#include "core/errors.h"
#include "core/io/file_bytes.h"
#include "core/io/output_policy.h"

namespace proreff {

namespace fs = std::filesystem;

namespace {

const char* kWhitespace = " \t\r\n\v\f";

/// Empty when `name` is a valid scan name, else what is wrong with it.
std::string scanNameProblem(const std::string& name) {
    if (name.empty()) return "empty scan name";
    if (name.find_first_of(kWhitespace) != std::string::npos)
        return fmt::format("scan name \"{}\" contains whitespace", name);
    if (name.find('/') != std::string::npos || name.find('\\') != std::string::npos)
        return fmt::format("scan name \"{}\" contains a path separator", name);
    if (name == "." || name == "..") return fmt::format("scan name \"{}\" is not allowed", name);
    if (name.front() == '#') return fmt::format("scan name \"{}\" starts with '#'", name);
    return {};
}

}  // namespace

std::vector<std::string> readScanList(const fs::path& file) {
    std::istringstream in(readFileBytes(file));
    std::vector<std::string> scans;
    std::set<std::string> seen;
    std::string line;
    for (int lineNo = 1; std::getline(in, line); ++lineNo) {
        const size_t first = line.find_first_not_of(kWhitespace);
        if (first == std::string::npos || line[first] == '#') continue;
        const size_t last = line.find_last_not_of(kWhitespace);
        std::string name = line.substr(first, last - first + 1);
        if (std::string problem = scanNameProblem(name); !problem.empty())
            throw DataError(file.string(), fmt::format("line {}: {}", lineNo, problem));
        if (!seen.insert(name).second)
            throw DataError(file.string(),
                            fmt::format("line {}: scan \"{}\" is listed twice", lineNo, name));
        scans.push_back(std::move(name));
    }
    return scans;
}

void writeScanList(const fs::path& file, const std::vector<std::string>& scans) {
    std::set<std::string> seen;
    std::string text;
    for (const std::string& scan : scans) {
        if (std::string problem = scanNameProblem(scan); !problem.empty())
            throw DataError(file.string(), problem);
        if (!seen.insert(scan).second)
            throw DataError(file.string(), fmt::format("scan \"{}\" is listed twice", scan));
        text += scan;
        text += '\n';
    }
    writeFileAtomic(file, text);
}

fs::path scanListPath(const fs::path& root) {
    return root / "scans.txt";
}

fs::path splitListPath(const fs::path& root, const std::string& split) {
    return root / ("scenes_" + split + ".txt");
}

fs::path connectivityPath(const fs::path& root, const std::string& scan) {
    return root / "connectivity" / (scan + "_connectivity.json");
}

bool isDataFolder(const fs::path& root) {
    std::error_code ec;
    return fs::is_regular_file(scanListPath(root), ec) &&
           fs::is_directory(root / "connectivity", ec);
}

DataFolder openDataFolder(const fs::path& root) {
    std::error_code ec;
    if (!fs::is_directory(root, ec)) throw DataError(root.string(), "is not a folder");
    const fs::path scanList = scanListPath(root);
    if (!fs::is_regular_file(scanList, ec))
        throw DataError(scanList.string(), "missing: a data folder lists its scans in scans.txt");
    declareInputTree(root, "the data folder");
    DataFolder folder;
    folder.root = root;
    folder.scans = readScanList(scanList);
    if (folder.scans.empty()) throw DataError(scanList.string(), "lists no scans");
    for (const std::string& scan : folder.scans) {
        const fs::path graph = connectivityPath(root, scan);
        if (!fs::is_regular_file(graph, ec))
            throw DataError(graph.string(),
                            fmt::format("missing: scan \"{}\" is listed in {} but has no "
                                        "connectivity file",
                                        scan, scanList.string()));
    }
    const std::set<std::string> known(folder.scans.begin(), folder.scans.end());
    for (const fs::directory_entry& entry : fs::directory_iterator(root, ec)) {
        const std::string name = entry.path().filename().string();
        std::error_code fileEc;
        if (!entry.is_regular_file(fileEc) || !name.starts_with("scenes_") ||
            !name.ends_with(".txt"))
            continue;
        const std::string split = name.substr(7, name.size() - 7 - 4);
        if (split.empty()) continue;
        std::vector<std::string> scans = readScanList(entry.path());
        for (const std::string& scan : scans)
            if (!known.count(scan))
                throw DataError(
                    entry.path().string(),
                    fmt::format("scan \"{}\" is not listed in {}", scan, scanList.string()));
        folder.splits.emplace(split, std::move(scans));
    }
    if (ec) throw DataError(root.string(), "cannot list folder: " + ec.message());
    return folder;
}

void requireScan(const DataFolder& folder, const std::string& scan) {
    if (std::find(folder.scans.begin(), folder.scans.end(), scan) != folder.scans.end()) return;
    std::string known;
    for (const auto& s : folder.scans) known += (known.empty() ? "" : ", ") + s;
    throw UsageError(folder.root.string() + ": unknown scan '" + scan + "'; scans: " + known);
}

std::string scanOrFirstOfSplit(const DataFolder& folder, const std::string& split,
                               const std::string& scan) {
    if (!scan.empty()) {
        requireScan(folder, scan);
        return scan;
    }
    const auto it = folder.splits.find(split);
    if (it == folder.splits.end() || it->second.empty())
        throw DataError(splitListPath(folder.root, split).string(),
                        "the " + split + " split lists no scans");
    return it->second.front();
}

}  // namespace proreff
