#pragma once
// What a file dialog shows of one folder (GL- and UI-free).
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace proreff {

struct DirectoryEntry {
    std::string name;
    bool directory = false;
    uintmax_t bytes = 0;  ///< files only
};

/// The entries of `dir`: its sub-folders first, then the files whose name ends with one of
/// `extensions` (every file when empty; case-sensitive, e.g. ".safetensors"), each group sorted
/// by name; names starting with '.' are left out, entries that vanish while listed are skipped.
/// Throws DataError naming the folder when it does not exist, is not a folder or cannot be read.
std::vector<DirectoryEntry> listDirectory(const std::filesystem::path& dir,
                                          const std::vector<std::string>& extensions = {});

}  // namespace proreff
