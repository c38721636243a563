#pragma once
// Line of sight in a SynthHouse building, and the goal viewpoints of an object.
#include <Eigen/Core>
#include <vector>

#include "core/synthhouse/synth_building.h"

namespace proreff {

/// True when the segment a-b passes through none of the parts (parts of `ignoreObject` skipped).
bool lineOfSight(const std::vector<SynthPart>& parts, const Eigen::Vector3d& a,
                 const Eigen::Vector3d& b, int ignoreObject = -1);

/// True when the segment a-b meets the box (slab test).
bool segmentHitsBox(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                    const Eigen::AlignedBox3d& box);

/// Viewpoints on the object's level (stair viewpoints of that level included) whose camera sees
/// the object's centre unoccluded within maxDistance metres. Empty for a bad object index.
std::vector<int> visibleFromViewpoints(const SynthBuilding& building, int object,
                                       double maxDistance = 2.5);

}  // namespace proreff
