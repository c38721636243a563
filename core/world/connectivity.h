#pragma once
// Reading and writing the Matterport3D simulator's connectivity files
// (`<scan>_connectivity.json`): a JSON array with one object per panorama viewpoint, holding
// `image_id`, `pose` (16 numbers, row-major camera-to-world), `included`, `visible`,
// `unobstructed` (one bool per viewpoint of the file) and `height`.
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "core/world/viewpoint.h"

namespace proreff {

/// Parses a connectivity file's text. Validates everything: JSON syntax, an array of objects,
/// a non-empty unique `image_id` string, 16 finite `pose` numbers (|x| <= 1e6) with bottom row
/// 0 0 0 1, `included` bool, `visible`/`unobstructed` bool arrays as long as the file, finite
/// `height` (|h| <= 100).
/// Unknown keys are ignored. Throws DataError(nameForErrors, "viewpoint <i> (<id>): <problem>").
std::vector<Viewpoint> parseConnectivity(std::string_view json, const std::string& nameForErrors);

/// Reads and parses a connectivity file. Throws DataError naming the file.
std::vector<Viewpoint> readConnectivity(const std::filesystem::path& file);

/// The simulator's compact format (no whitespace, keys in the simulator's order, numbers that
/// read back bit-exact). Throws DataError(nameForErrors, ...) if the viewpoints would not read
/// back (see parseConnectivity).
std::string formatConnectivity(const std::vector<Viewpoint>& viewpoints,
                               const std::string& nameForErrors = "connectivity");

/// Writes formatConnectivity() to a temporary file beside `file`, then renames it over `file`
/// (readers never see half a file). Creates missing parent folders. Throws DataError naming
/// the file on invalid viewpoints or I/O failure.
void writeConnectivity(const std::filesystem::path& file, const std::vector<Viewpoint>& viewpoints);

}  // namespace proreff
