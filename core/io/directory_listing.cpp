#include "core/io/directory_listing.h"

#include <algorithm>
#include <system_error>

#include "core/errors.h"

namespace proreff {
namespace fs = std::filesystem;

namespace {

bool endsWith(const std::string& name, const std::string& suffix) {
    return name.size() >= suffix.size() &&
           name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

std::vector<DirectoryEntry> listDirectory(const fs::path& dir,
                                          const std::vector<std::string>& extensions) {
    std::error_code ec;
    const fs::file_status status = fs::status(dir, ec);
    if (ec || !fs::exists(status)) throw DataError(dir.string(), "no such folder");
    if (!fs::is_directory(status)) throw DataError(dir.string(), "not a folder");
    fs::directory_iterator it(dir, fs::directory_options::skip_permission_denied, ec);
    if (ec) throw DataError(dir.string(), "cannot be read: " + ec.message());
    std::vector<DirectoryEntry> folders, files;
    for (; it != fs::directory_iterator(); it.increment(ec)) {
        if (ec) throw DataError(dir.string(), "cannot be read: " + ec.message());
        const std::string name = it->path().filename().string();
        if (name.empty() || name.front() == '.') continue;
        std::error_code entryError;
        if (it->is_directory(entryError)) {
            folders.push_back({name, true, 0});
            continue;
        }
        if (entryError || !it->is_regular_file(entryError)) continue;
        if (!extensions.empty() &&
            std::none_of(extensions.begin(), extensions.end(),
                         [&](const std::string& e) { return endsWith(name, e); }))
            continue;
        const uintmax_t bytes = it->file_size(entryError);
        if (!entryError) files.push_back({name, false, bytes});
    }
    auto byName = [](const DirectoryEntry& a, const DirectoryEntry& b) { return a.name < b.name; };
    std::sort(folders.begin(), folders.end(), byName);
    std::sort(files.begin(), files.end(), byName);
    folders.insert(folders.end(), files.begin(), files.end());
    return folders;
}

}  // namespace proreff
