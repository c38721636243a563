#pragma once
// The benchmark's challenges for the buildings of a split (README, "Object search").
//
// Per building (its own seeded generator: the run's seed and the scan name):
//  - candidate targets: target categories with at least one goal viewpoint and a start from which
//    a goal is reachable (search_world.h goalNodes());
//  - targets: drawn without replacement, each with weight 1 / (buildings of the split that hold
//    the category), so targets are distinct within a building and rare ones are preferred; with
//    fewer candidates than perBuilding the drawn list repeats (with other starts), but never a
//    (start, target) pair twice: a building whose pairs run out gives fewer challenges;
//  - starts: uniformly drawn viewpoints outside the success region (success_region.h: not a goal,
//    and no spin that passes the stop test for the target), with a finite path to a goal, at least
//    minStartDistance (graph metres) from the nearest goal when any is, not reused in the
//    building when possible; in buildings of several floors, round(multiFloorShare * perBuilding)
//    challenges (those whose target allows it, in order) start on a floor without a goal.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>

#include "core/features/encoder_role.h"
#include "core/search/challenge.h"
#include "core/world/goal_viewpoints.h"

namespace proreff {

struct ChallengeOptions {
    int perBuilding = 5;  ///< Default 5.
    uint64_t seed = 0;
    double multiFloorShare = 0.4;         ///< Default 0.4.
    double minStartDistance = 3.0;        ///< metres along the graph. Default 3.
    double tauStop = 0.55;                ///< the stop test the starts must fail. Default 0.55.
    std::string stopEncoder = kDinoRole;  ///< role; its cloud must be extracted
    GoalOptions goals;
};

/// Challenges for every scan of `split` ("all" = every scan of scans.txt); each records its
/// target's success-region share. Throws UsageError for an unknown split (listing the known
/// ones), DataError for unreadable building data or a missing stop-encoder cloud.
/// `onBuilding` (optional) is called after each building's goals are derived.
ChallengeSet makeChallenges(const std::filesystem::path& root, const std::string& split,
                            const ChallengeOptions& options = {},
                            const std::function<void(const std::string& scan)>& onBuilding = {});

}  // namespace proreff
