#pragma once
// Goal viewpoints of every annotated object, derived from what a data folder holds, by one of
// these rules (GoalSource):
//  - instances (SynthHouse): the viewpoints whose rig images show at least `minPixelShare` of an
//    image of the object's instance id within `maxDistance` metres (depth);
//  - boxes (real Matterport3D, no instance images): the same threshold on the pixels where the
//    object's .house box is visible and unoccluded in the depth image (core/world/box_goals.h);
//  - distance (a folder without rig images, such as the tests' hand-made worlds): the viewpoints
//    of the object's level within `maxDistance` of its centre, no occlusion test.
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "core/matterport/house.h"
#include "core/world/viewpoint.h"

namespace proreff {

enum class GoalSource {
    Auto,       ///< Instances where DATA/<scan>/synth_instance_images exists, else Boxes where the
                ///< scan's camera .conf exists, else Distance
    Instances,  ///< instance images + depth (SynthHouse only)
    Boxes,      ///< .house object boxes + depth (any folder with rig images)
    Distance,   ///< distance to the object's centre on its level (no images needed, no occlusion)
};

/// "auto", "instances", "boxes", "distance".
const char* goalSourceName(GoalSource source);
/// The names a user picks from (the command line's --goals): auto, instances, boxes. Distance is
/// what Auto resolves to without rig images, not a choice.
std::vector<std::string> goalSourceNames();
/// The source named `name` (one of goalSourceNames()); throws UsageError listing them otherwise.
GoalSource parseGoalSource(std::string_view name);

struct GoalOptions {
    double maxDistance = 2.5;     ///< metres of depth (Distance: from the viewpoint). Default 2.5.
    double minPixelShare = 2e-4;  ///< of one rig image's pixels (16 px at 320 x 256)
    int threads = 0;              ///< 0 = all cores
    GoalSource source = GoalSource::Auto;
};

/// The rule `source` resolves to for `scan` (Auto -> Instances, Boxes or Distance; others stay).
GoalSource resolvedGoalSource(const std::filesystem::path& root, const std::string& scan,
                              GoalSource source);

/// Per .house object (index), the sorted indices (into `viewpoints`, connectivity file order) of
/// its goal viewpoints; a viewpoint that is not `included` or has no rig images is no goal.
/// Throws DataError naming a missing or unreadable .conf or image (Instances on a folder without
/// instance images: naming the missing folder).
std::vector<std::vector<int>> goalViewpoints(const std::filesystem::path& root,
                                             const std::string& scan,
                                             const std::vector<Viewpoint>& viewpoints,
                                             const House& house, const GoalOptions& options = {});

}  // namespace proreff
