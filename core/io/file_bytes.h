#pragma once
// Whole-file reads and atomic whole-file writes, with DataError naming the file on failure.
#include <filesystem>
#include <string>
#include <string_view>

namespace proreff {

/// The file's bytes. Throws DataError naming the file when it is missing or unreadable.
std::string readFileBytes(const std::filesystem::path& path);

/// Writes `bytes` to a temporary file beside `path`, then renames it over `path`, so readers see
/// the old or the new file, never a partial one; `durable` fsyncs it first (false for bulk
/// writes into a staging folder that is synced whole, core/io/output_policy.h).
/// Creates missing parent folders.
/// Throws DataError naming the file on failure (the temporary file is removed).
void writeFileAtomic(const std::filesystem::path& path, std::string_view bytes,
                     bool durable = true);

}  // namespace proreff
