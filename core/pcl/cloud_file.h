#pragma once
// Point clouds written as PCD or PLY through PCL's io, for pcl_viewer, CloudCompare and the
// like: positions, an optional colour per point and any number of named float scalars
// (similarity, predictions, cell scores; NaN where a value is undefined). This header is
// PCL-free; PCL's headers stay in cloud_file.cpp.
#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace proreff {

struct CloudScalar {
    std::string name;           ///< a field name: letters, digits and '_', not x/y/z/rgb
    std::vector<float> values;  ///< one a point
};

struct CloudExport {
    std::vector<std::array<float, 3>> positions;
    std::vector<std::array<uint8_t, 3>> colors;  ///< one a point, or empty (no rgb field)
    std::vector<CloudScalar> scalars;
};

/// Writes `cloud` as binary (or `ascii`) PCD for a ".pcd" file or PLY for ".ply": fields x y z,
/// rgb when colours are given (PLY: red green blue), then one float field per scalar. Atomic:
/// a staging file in the same folder is renamed over `file`. Throws UsageError for another
/// extension, a bad or repeated scalar name, or a colour / scalar count that differs from the
/// positions'; DataError naming the file when PCL cannot write it.
void writeCloudFile(const std::filesystem::path& file, const CloudExport& cloud,
                    bool ascii = false);

}  // namespace proreff
