#include "core/search/make_challenges.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <set>

#include "core/errors.h"
#include "core/features/synth_random.h"
#include "core/search/search_world.h"
#include "core/search/success_region.h"
#include "core/util/rng.h"
#include "core/world/data_folder.h"
#include "core/world/floors.h"

namespace proreff {

namespace fs = std::filesystem;

namespace {

struct TargetInfo {
    std::string name;
    std::vector<int> goals;
    std::vector<double> toGoal;  ///< graph distance of every node to the nearest goal
    std::set<int> goalFloors;
    std::vector<int> starts;  ///< nodes outside the success region with a finite path to a goal
    bool allowsMulti = false;
    double successShare = 0;  ///< of the building's nodes
};

TargetInfo targetInfo(const SearchWorld& world, const std::string& name,
                      const std::vector<int>& goals, const ChallengeOptions& o) {
    const NavGraph& graph = world.graph();
    TargetInfo t{name, goals, {}, {}, {}, false, 0};
    const std::vector<char> region = successRegion(world, name, goals, o.stopEncoder, o.tauStop);
    t.successShare = double(std::count(region.begin(), region.end(), 1)) /
                     double(std::max(1, graph.nodeCount()));
    t.toGoal.assign(size_t(graph.nodeCount()), std::numeric_limits<double>::infinity());
    std::vector<char> isGoal(size_t(graph.nodeCount()), 0);
    for (int g : goals) {
        isGoal[size_t(g)] = 1;
        t.goalFloors.insert(world.floors()[size_t(g)]);
        const auto& row = graph.distanceRow(g);
        for (size_t n = 0; n < row.size(); ++n) t.toGoal[n] = std::min(t.toGoal[n], row[n]);
    }
    for (int n = 0; n < graph.nodeCount(); ++n) {
        if (region[size_t(n)] || !std::isfinite(t.toGoal[size_t(n)])) continue;
        t.starts.push_back(n);
        if (!t.goalFloors.count(world.floors()[size_t(n)])) t.allowsMulti = true;
    }
    return t;
}

/// A uniformly drawn element of the first non-empty candidate list.
int drawFirst(Rng& rng, const std::vector<std::vector<int>>& lists) {
    for (const auto& l : lists)
        if (!l.empty()) return l[size_t(rng.uniformInt(0, int(l.size()) - 1))];
    return -1;
}

std::vector<Challenge> buildingChallenges(const SearchWorld& world,
                                          const std::map<std::string, int>& buildingsWith,
                                          const ChallengeOptions& o) {
    Rng rng(synth::hashString(world.scan(), mix64(o.seed)));
    std::vector<TargetInfo> candidates;
    for (const auto& [name, goals] : world.goalNodes()) {
        TargetInfo t = targetInfo(world, name, goals, o);
        if (!t.starts.empty()) candidates.push_back(std::move(t));
    }
    if (candidates.empty()) return {};

    std::vector<const TargetInfo*> order;  // weighted draw without replacement
    std::vector<const TargetInfo*> pool;
    for (const TargetInfo& t : candidates) pool.push_back(&t);
    while (!pool.empty() && int(order.size()) < o.perBuilding) {
        double total = 0;
        for (const TargetInfo* t : pool) total += 1.0 / buildingsWith.at(t->name);
        double u = rng.uniform() * total;
        size_t pick = pool.size() - 1;
        for (size_t i = 0; i < pool.size(); ++i) {
            u -= 1.0 / buildingsWith.at(pool[i]->name);
            if (u < 0) {
                pick = i;
                break;
            }
        }
        order.push_back(pool[pick]);
        pool.erase(pool.begin() + long(pick));
    }

    const bool severalFloors = floorCount(world.floors()) > 1;
    const int multiQuota = severalFloors ? int(std::lround(o.multiFloorShare * o.perBuilding)) : 0;
    int multiCount = 0;
    std::set<int> usedStarts;
    std::set<std::pair<int, std::string>> usedPairs;  // never the same (start, target) twice
    std::vector<Challenge> out;
    // Targets in turn; one whose starts are all used is passed over, and the building ends with
    // fewer challenges once every target's are.
    for (size_t k = 0, exhausted = 0; int(out.size()) < o.perBuilding && exhausted < order.size();
         ++k) {
        const TargetInfo& t = *order[k % order.size()];
        const bool wantMulti = multiCount < multiQuota && t.allowsMulti;
        // Preference tiers: wanted floor type, far enough, unused; relaxed one by one.
        std::vector<std::vector<int>> tiers(8);
        for (int n : t.starts) {
            if (usedPairs.count({n, t.name})) continue;
            const bool goalFloor = t.goalFloors.count(world.floors()[size_t(n)]) > 0;
            const bool floorOk = wantMulti ? !goalFloor : goalFloor;
            const bool far = t.toGoal[size_t(n)] >= o.minStartDistance;
            const bool fresh = !usedStarts.count(n);
            const int tier = (floorOk ? 0 : 4) + (far ? 0 : 2) + (fresh ? 0 : 1);
            tiers[size_t(tier)].push_back(n);
        }
        const int start = drawFirst(rng, tiers);
        if (start < 0) {
            ++exhausted;
            continue;
        }
        exhausted = 0;
        usedStarts.insert(start);
        usedPairs.insert({start, t.name});
        Challenge c;
        c.id = world.scan() + "-" + std::to_string(out.size());
        c.scan = world.scan();
        c.start = world.graph().id(start);
        c.target = t.name;
        c.startFloor = world.floors()[size_t(start)];
        for (int g : t.goals) {
            c.goals.push_back(world.graph().id(g));
            c.goalFloors.push_back(world.floors()[size_t(g)]);
        }
        c.multiFloor = !t.goalFloors.count(c.startFloor);
        c.successShare = t.successShare;
        multiCount += c.multiFloor;
        out.push_back(std::move(c));
    }
    return out;
}

}  // namespace

ChallengeSet makeChallenges(const fs::path& root, const std::string& split,
                            const ChallengeOptions& options,
                            const std::function<void(const std::string&)>& onBuilding) {
    const DataFolder folder = openDataFolder(root);
    std::vector<std::string> scans;
    if (split == "all") {
        scans = folder.scans;
    } else {
        const auto it = folder.splits.find(split);
        if (it == folder.splits.end()) {
            std::string known = "all";
            for (const auto& [name, list] : folder.splits) known += ", " + name;
            throw UsageError("unknown split '" + split + "' in " + root.string() +
                             " (known: " + known + ")");
        }
        scans = it->second;
    }
    if (options.perBuilding < 1) throw UsageError("--per-building must be at least 1");

    SearchWorldOptions worldOptions;
    worldOptions.encoders = {options.stopEncoder};
    worldOptions.goalOptions = options.goals;
    std::vector<std::unique_ptr<SearchWorld>> worlds;
    std::map<std::string, int> buildingsWith;
    for (const std::string& scan : scans) {
        worlds.push_back(std::make_unique<SearchWorld>(root, scan, worldOptions));
        for (const auto& [name, goals] : worlds.back()->goalNodes()) ++buildingsWith[name];
        if (onBuilding) onBuilding(scan);
    }
    ChallengeSet set;
    set.data = root.string();
    set.split = split;
    set.seed = options.seed;
    for (const auto& world : worlds)
        for (Challenge& c : buildingChallenges(*world, buildingsWith, options))
            set.challenges.push_back(std::move(c));
    return set;
}

}  // namespace proreff
