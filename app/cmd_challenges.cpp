// proreff challenges: the benchmark's challenges for the buildings of a split.
#include <fmt/core.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>

#include "app/commands.h"
#include "app/option_checks.h"
#include "core/errors.h"
#include "core/io/output_policy.h"
#include "core/search/challenge_io.h"
#include "core/search/make_challenges.h"
#include "core/world/data_folder.h"
#include "core/world/goal_viewpoints.h"

namespace proreff::app {
namespace {

namespace fs = std::filesystem;

struct Options {
    fs::path data, out;
    std::string split = "test";
    std::string goals = goalSourceName(GoalSource::Auto);
    ChallengeOptions challenge;
};

void run(Options& o) {
    o.challenge.goals.source = parseGoalSource(o.goals);
    declareInputTree(o.data, "the data folder");
    claimOutput(o.out, "--out");
    const GoalSource source = o.challenge.goals.source;
    const ChallengeSet set =
        makeChallenges(o.data, o.split, o.challenge, [&](const std::string& s) {
            fmt::print(stderr, "goals of {} derived ({})\n", s,
                       goalSourceName(resolvedGoalSource(o.data, s, source)));
        });
    if (set.challenges.empty())
        throw DataError(o.data.string(), "no challenge could be made in split '" + o.split +
                                             "' (no target with a goal viewpoint and a start)");
    writeChallenges(o.out, set);
    std::set<std::string> targets;
    std::map<std::string, int> perScan;
    int multi = 0;
    double share = 0;
    for (const Challenge& c : set.challenges) {
        ++perScan[c.scan];
        targets.insert(c.target);
        multi += c.multiFloor;
        share += c.successShare;
    }
    fmt::print(
        "{} challenges in {} buildings ({} multi-floor), {} distinct targets, success region "
        "{:.1f}% of a building on average -> {}\n",
        set.challenges.size(), perScan.size(), multi, targets.size(),
        100.0 * share / double(set.challenges.size()), o.out.string());
    const long fewer = std::count_if(perScan.begin(), perScan.end(), [&](const auto& p) {
        return p.second < o.challenge.perBuilding;
    });
    if (fewer > 0)
        fmt::print(stderr,
                   "warning: {} of {} buildings gave fewer than {} challenges: each (start, "
                   "target) pair is used once\n",
                   fewer, perScan.size(), o.challenge.perBuilding);
}

void setup(CLI::App& root) {
    auto o = std::make_shared<Options>();
    auto* cmd = root.add_subcommand("challenges", "The benchmark's challenges for a split");
    cmd->add_option("--data", o->data, "Data folder (Matterport3D layout)")->required();
    std::vector<std::string> splits = splitChoices();
    splits.push_back("all");
    addChoice(*cmd, "--split", o->split, splits, "Split list (test, val, train) or all")
        ->capture_default_str();
    cmd->add_option("--out", o->out, "Challenge file (JSON)")->required();
    addInt(*cmd, "--per-building", o->challenge.perBuilding, 1, 1000000, "Challenges per building")
        ->capture_default_str();
    addSeed(*cmd, "--seed", o->challenge.seed, "Random seed")->capture_default_str();
    addReal(*cmd, "--multi-floor-share", o->challenge.multiFloorShare, 0, 1, false, false,
            "Share of challenges starting on a floor without a goal (buildings of "
            "several floors)")
        ->capture_default_str();
    addReal(*cmd, "--min-distance", o->challenge.minStartDistance, 0, 1e6, false, false,
            "Preferred least graph distance from the start to a goal, metres")
        ->capture_default_str();
    addReal(*cmd, "--goal-distance", o->challenge.goals.maxDistance, 0, 1000, true, false,
            "A goal viewpoint sees the target within this distance, metres")
        ->capture_default_str();
    addChoice(*cmd, "--goals", o->goals, goalSourceNames(),
              "Goal rule: instances (instance images + depth, SynthHouse), boxes (.house "
              "object boxes + depth, any data) or auto (instances where the images exist)")
        ->capture_default_str();
    addReal(*cmd, "--tau-stop", o->challenge.tauStop, 0, 1, true, true,
            "Starts fail this stop test (use the value `search` runs with)")
        ->capture_default_str();
    addInt(*cmd, "--threads", o->challenge.goals.threads, 0, kMaxThreads,
           "Worker threads (0 = all cores)");
    cmd->callback([o] { run(*o); });
}

}  // namespace
PROREFF_VERB(challenges, setup);
}  // namespace proreff::app
