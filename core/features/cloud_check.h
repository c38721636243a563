#pragma once
// The one check of a feature cloud's contents, run by StoredFeatureCloud on every open (so every
// verb that reads a cloud gets it): finite positions, finite and non-zero embeddings, viewpoint
// and camera indices in range. Counts and shapes are checked before it, against meta.json.
// One vectorisable pass over the arrays: about a second for 10 GB of float16 embeddings.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>

namespace proreff {

/// Images of the Matterport3D rig (3 cameras x 6 yaws): camera.npy holds camera * 6 + yaw.
inline constexpr int kRigImages = 18;

struct CloudArrays {
    std::span<const float> positions;      ///< 3 n
    std::span<const uint16_t> embeddings;  ///< n * dim float16
    int dim = 0;
    std::span<const int32_t> viewpoints;  ///< n, each in [0, viewpointCount)
    std::span<const uint8_t> cameras;     ///< n, each in [0, kRigImages)
    int32_t viewpointCount = 0;
};

/// Throws DataError naming the array's file in `dir` and the first bad row ("row 12: position
/// (nan, 0, 1) is not finite", "row 3: the embedding is all zeros", "row 7: camera 200 outside
/// the rig's 18 images").
void checkCloudContents(const std::filesystem::path& dir, const CloudArrays& cloud);

}  // namespace proreff
