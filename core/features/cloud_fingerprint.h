#pragma once
// What identifies a stored feature cloud without reading its arrays: encoder, width, grid, point
// count and a hash of its meta.json (which lists the viewpoints and is rewritten by every
// extraction). A run folder and a training checkpoint record the fingerprints of the clouds they
// read, and a resume on any other cloud is refused.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace proreff {

/// "<encoder> E=<dim> grid <r>x<c> <points> points meta <16 hex digits>" of the cloud in `dir`
/// (its "<dir>.old" when a cut swap is read in place). Throws DataError naming meta.json when it
/// is missing or malformed.
std::string cloudFingerprint(const std::filesystem::path& dir);

/// One 16-hex-digit hash of the fingerprints of `encoder`'s clouds of `scans` in `data`, in
/// order (e.g. a training run's train and val scans). Throws DataError as cloudFingerprint.
std::string cloudsFingerprint(const std::filesystem::path& data,
                              const std::vector<std::string>& scans, const std::string& encoder);

}  // namespace proreff
