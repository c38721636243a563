#include "core/data/data_profile.h"

#include <algorithm>
#include <sstream>

#include "core/data/target_categories.h"
#include "core/errors.h"
#include "core/io/file_bytes.h"
#include "core/synthhouse/catalogue.h"
#include "core/synthhouse/synth_encoders.h"

namespace fs = std::filesystem;

namespace proreff {

fs::path targetListPath(const fs::path& data) {
    return data / "targets.txt";
}

namespace {

std::vector<std::string> readTargetList(const fs::path& file) {
    std::istringstream in(readFileBytes(file));
    std::vector<std::string> names;
    std::string line;
    for (int number = 1; std::getline(in, line); ++number) {
        if (const size_t hash = line.find('#'); hash != std::string::npos) line.erase(hash);
        const size_t b = line.find_first_not_of(" \t\r"), e = line.find_last_not_of(" \t\r");
        if (b == std::string::npos) continue;
        const std::string name = line.substr(b, e - b + 1);
        if (std::find(names.begin(), names.end(), name) != names.end())
            throw DataError(file.string(),
                            "line " + std::to_string(number) + ": '" + name + "' is listed twice");
        names.push_back(name);
    }
    if (names.empty()) throw DataError(file.string(), "lists no target names");
    return names;
}

}  // namespace

DataProfile::DataProfile(fs::path root) : root_(std::move(root)) {
    if (fs::exists(root_ / "synthhouse.json")) {
        kind_ = DataKind::Synthetic;
        targetNames_ = synthCatalogue().targetCategories();
    } else if (fs::exists(targetListPath(root_))) {
        targetNames_ = readTargetList(targetListPath(root_));
        listed_ = true;
    }
}

bool DataProfile::isTarget(const HouseCategory& category) const {
    const bool synth = kind_ == DataKind::Synthetic;
    if (!isTargetCategory(category, synth)) return false;
    return !listed_ || std::find(targetNames_.begin(), targetNames_.end(),
                                 targetNameOf(category, synth)) != targetNames_.end();
}

std::string DataProfile::targetName(const HouseCategory& category) const {
    return targetNameOf(category, kind_ == DataKind::Synthetic);
}

std::unique_ptr<Encoder> DataProfile::encoder(const std::string& spec, int grid) const {
    return createWorldEncoder(spec, grid, worldEncoderKnobs(root_));
}

}  // namespace proreff
