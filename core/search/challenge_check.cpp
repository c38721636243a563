#include "core/search/challenge_check.h"

#include <fmt/core.h>

#include <algorithm>
#include <map>
#include <memory>

#include "core/errors.h"

namespace proreff {

void checkChallenge(const SearchWorld& world, const Challenge& ch) {
    const std::string name = "challenge " + ch.id;
    if (ch.scan != world.scan())
        throw UsageError(name + ": scan '" + ch.scan + "' is not the world's (" + world.scan() +
                         ")");
    const auto& categories = world.categories();
    if (!categories.empty() && !std::binary_search(categories.begin(), categories.end(), ch.target))
        throw UsageError(name + ": target '" + ch.target + "' is not an object category of " +
                         ch.scan);
    const NavGraph& graph = world.graph();
    const int start = graph.nodeOf(ch.start);
    if (start < 0)
        throw UsageError(name + ": start '" + ch.start + "' is not a viewpoint of " + ch.scan);
    for (size_t k = 0; k < ch.goals.size(); ++k) {
        const int g = graph.nodeOf(ch.goals[k]);
        if (g < 0)
            throw UsageError(name + ": goal '" + ch.goals[k] + "' is not a viewpoint of " +
                             ch.scan);
        if (g == start)
            throw UsageError(name + ": the start '" + ch.start +
                             "' is one of its goals (the episode would succeed before a step)");
        const double away = world.distanceToCategory(ch.target, g);
        if (away > kGoalSeesTargetWithin)
            throw UsageError(fmt::format(
                "{}: goal '{}' is {:.1f} m from the nearest {} of {}; a goal sees its target "
                "(within {} m of depth), so no goal lies more than {} m away",
                name, ch.goals[k], away, ch.target, ch.scan, GoalOptions{}.maxDistance,
                kGoalSeesTargetWithin));
        if (ch.floorsRecorded && k < ch.goalFloors.size() &&
            ch.goalFloors[k] != world.floors()[size_t(g)])
            throw UsageError(fmt::format("{}: goal '{}' is on floor {} of {}, the file says {}",
                                         name, ch.goals[k], world.floors()[size_t(g)], ch.scan,
                                         ch.goalFloors[k]));
    }
    if (!ch.floorsRecorded) return;
    const int startFloor = world.floors()[size_t(start)];
    if (ch.startFloor != startFloor)
        throw UsageError(fmt::format("{}: the start is on floor {} of {}, the file says {}", name,
                                     startFloor, ch.scan, ch.startFloor));
    const bool multi =
        std::find(ch.goalFloors.begin(), ch.goalFloors.end(), startFloor) == ch.goalFloors.end();
    if (ch.multiFloor != multi)
        throw UsageError(fmt::format("{}: multi_floor is {} but {} goal is on the start's floor",
                                     name, ch.multiFloor, multi ? "no" : "a"));
}

void requireChallengeScan(const DataFolder& folder, const std::filesystem::path& data,
                          const Challenge& ch) {
    if (std::find(folder.scans.begin(), folder.scans.end(), ch.scan) == folder.scans.end())
        throw UsageError("challenge " + ch.id + ": unknown scan '" + ch.scan + "' (not in " +
                         scanListPath(data).string() + ")");
}

void checkChallenges(const std::filesystem::path& data, const ChallengeSet& set) {
    const DataFolder folder = openDataFolder(data);
    SearchWorldOptions options;
    options.goals = false;
    options.encoders.clear();
    std::map<std::string, std::unique_ptr<SearchWorld>> worlds;
    for (const Challenge& ch : set.challenges) {
        requireChallengeScan(folder, data, ch);
        auto& world = worlds[ch.scan];
        if (!world) world = std::make_unique<SearchWorld>(data, ch.scan, options);
        checkChallenge(*world, ch);
    }
}

}  // namespace proreff
