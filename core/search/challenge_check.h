#pragma once
// A challenge file checked against the world before any episode, so a wrong file fails at once
// with the challenge named instead of after episodes have run (or been played by a person).
#include <filesystem>

#include "core/search/challenge.h"
#include "core/search/search_world.h"
#include "core/world/data_folder.h"

namespace proreff {

/// How far from its target a goal viewpoint may lie: a goal sees the target within 2.5 m of depth
/// (core/world/goal_viewpoints.h), and a pixel at the edge of a rig image lies farther than its
/// depth, so twice that bounds every goal of either goal rule.
inline constexpr double kGoalSeesTargetWithin = 5.0;

/// Throws UsageError naming the challenge when it does not fit `world`: another scan, a start or
/// goal that is not a viewpoint, a target that is not an object category of the building, a
/// goal farther than kGoalSeesTargetWithin from every object of the target's category (it cannot
/// see it; a near but occluded goal is not caught), a start that is one of its goals, or (when
/// the file records them) a start floor, goal floors or multi_floor flag that disagree with the
/// world's floors.
void checkChallenge(const SearchWorld& world, const Challenge& challenge);

/// Throws UsageError naming the challenge when its scan is not in `folder` (opened from `data`).
void requireChallengeScan(const DataFolder& folder, const std::filesystem::path& data,
                          const Challenge& challenge);

/// Every challenge of `set` against its building in `data` (a graph-only world per scan).
/// Throws UsageError naming the challenge, or naming the scan list for an unknown scan.
void checkChallenges(const std::filesystem::path& data, const ChallengeSet& set);

}  // namespace proreff
