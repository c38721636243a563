#pragma once
// Whole-file I/O that readers can trust: a file is read in one go, and written to a temporary
// file beside the target that is then renamed over it, so no reader sees half a file.
#include <filesystem>
#include <string>
#include <string_view>

namespace proreff {

/// The whole content of `file`. Throws DataError naming the file when it is missing, a
/// folder, or unreadable.
std::string readWholeFile(const std::filesystem::path& file);

/// Writes `content` to `<file>.tmp-<pid>` and renames it onto `file`; creates missing parent
/// folders. Throws DataError naming the file on any I/O failure (the temporary is removed).
void writeFileAtomically(const std::filesystem::path& file, std::string_view content);

}  // namespace proreff
