#pragma once
// Goal viewpoints of every annotated object, derived from what a data folder holds: with instance
// images (SynthHouse), the viewpoints whose rig images show at least `minPixelShare` of an image
// of the object within `maxDistance` metres (depth); without them (real Matterport3D), the
// viewpoints of the object's level within `maxDistance` of its centre (no occlusion test).
#include <filesystem>
#include <string>
#include <vector>

#include "core/matterport/house.h"
#include "core/world/viewpoint.h"

namespace proreff {

struct GoalOptions {
    double maxDistance = 2.5;     ///< metres from the camera (images) or the viewpoint (fallback)
    double minPixelShare = 2e-4;  ///< of one rig image's pixels (16 px at 320 x 256)
    int threads = 0;              ///< 0 = all cores
};

/// Per .house object (index), the sorted indices (into `viewpoints`, connectivity file order) of
/// its goal viewpoints. Throws DataError naming a missing or unreadable image.
std::vector<std::vector<int>> goalViewpoints(const std::filesystem::path& root,
                                             const std::string& scan,
                                             const std::vector<Viewpoint>& viewpoints,
                                             const House& house, const GoalOptions& options = {});

}  // namespace proreff
