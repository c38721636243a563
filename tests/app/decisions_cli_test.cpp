// `proreff decisions` from the command line: `search` on the tiny world's two-floor building,
// then the decision analysis of its run folder, checked against the episodes and the graph's
// floors; and its errors (a wrong number of --data, a data folder the run did not play on, a run
// folder without episodes, a corrupt episode line).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "core/features/feature_store.h"
#include "core/search/challenge_io.h"
#include "core/search/episode_io.h"
#include "core/search/search_world.h"
#include "run_cli.h"

using namespace proreff;
using namespace proreff::test;
namespace fs = std::filesystem;

namespace {

/// What decisions.json must say of one agent's episodes, counted from the episodes with the
/// floors of the building's graph.
struct Expected {
    int episodes = 0, onTarget = 0, offTarget = 0, multiFloor = 0;
    std::vector<int> steps;  ///< per multi-floor episode that reached a target floor
};

Expected expectedFrom(const std::vector<Episode>& episodes, const SearchWorld& world) {
    std::map<std::string, int> floorOf;
    for (int n = 0; n < world.graph().nodeCount(); ++n)
        floorOf[world.graph().id(n)] = world.floors()[size_t(n)];
    Expected x;
    for (const Episode& e : episodes) {
        ++x.episodes;
        std::set<int> targets;
        for (const std::string& g : e.goals) targets.insert(floorOf.at(g));
        int reached = targets.count(floorOf.at(e.start)) ? 0 : -1;
        for (const StepRecord& s : e.decisions) {
            ++(targets.count(floorOf.at(s.at)) ? x.onTarget : x.offTarget);
            for (const std::string& p : s.passed)
                if (reached < 0 && targets.count(floorOf.at(p))) reached = s.step;
        }
        if (e.multiFloor) {
            ++x.multiFloor;
            if (reached >= 0) x.steps.push_back(reached);
        }
    }
    std::sort(x.steps.begin(), x.steps.end());
    return x;
}

}  // namespace

TEST(DecisionsCli, SearchThenDecisionsOnTheTwoFloorBuilding) {
    TempDir dir("decisions_cli");
    const fs::path data = dir.path / "data";
    makeTinyWorld(data, dir.path, "--encoder synth-dino");  // BFS needs only the stop test's cloud
    if (HasFatalFailure()) return;
    // The tiny world's val building has two floors, so some of its challenges are multi-floor.
    const fs::path challenges = dir.path / "c.json";
    CliResult r = runCli(
        "challenges --data " + quoted(data) + " --split val --seed 2 --out " + quoted(challenges),
        dir.path);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const ChallengeSet set = readChallenges(challenges);
    ASSERT_TRUE(std::any_of(set.challenges.begin(), set.challenges.end(),
                            [](const Challenge& c) { return c.multiFloor; }));
    const fs::path runs = dir.path / "runs";
    r = runCli("search --data " + quoted(data) + " --challenges " + quoted(challenges) +
                   " --agents bfs --seed 3 --out " + quoted(runs),
               dir.path);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    // No feature cloud is read: remove them.
    const std::string scan = set.challenges.front().scan;
    for (const char* e : {"synth-dino", "synth-clip"}) fs::remove_all(featureDir(data, scan, e));

    const fs::path out = dir.path / "decisions";
    r = runCli("decisions " + quoted(runs) + " --data " + quoted(data) + " --out " + quoted(out),
               dir.path);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("## BFS"), std::string::npos) << r.out;
    ASSERT_TRUE(fs::exists(out / "decisions.md"));
    ASSERT_TRUE(fs::exists(out / "decisions.json"));
    const std::string md = slurpFile(out / "decisions.md");
    EXPECT_NE(r.out.find(md), std::string::npos) << "the markdown printed is the file's";

    SearchWorldOptions graphOnly;
    graphOnly.encoders.clear();
    graphOnly.goals = false;
    const SearchWorld world(data, scan, graphOnly);
    const Expected x = expectedFrom(readEpisodeFile(runs / "episodes.jsonl").episodes, world);
    ASSERT_GT(x.multiFloor, 0);
    ASSERT_GT(x.offTarget, 0);
    const nlohmann::json j = nlohmann::json::parse(slurpFile(out / "decisions.json"));
    ASSERT_EQ(j["agents"].size(), 1u);
    const nlohmann::json& bfs = j["agents"][0];
    EXPECT_EQ(bfs["agent"], "bfs");
    EXPECT_EQ(bfs["episodes"], x.episodes);
    EXPECT_EQ(bfs["target_floor"]["decisions"], x.onTarget);
    EXPECT_EQ(bfs["other_floor"]["decisions"], x.offTarget);
    int modes = 0;
    for (const auto& [mode, figure] : bfs["other_floor"]["modes"].items())
        modes += figure["count"].get<int>();
    EXPECT_EQ(modes, x.offTarget);
    EXPECT_EQ(bfs["multi_floor"]["episodes"], x.multiFloor);
    EXPECT_EQ(bfs["multi_floor"]["steps"], nlohmann::json(x.steps));
    EXPECT_EQ(bfs["multi_floor"]["never"], x.multiFloor - int(x.steps.size()));
    EXPECT_NE(md.find("| decisions | " + std::to_string(x.onTarget) + " | " +
                      std::to_string(x.offTarget) + " |"),
              std::string::npos)
        << md;

    // Two run folders, --data once per run: both counted.
    r = runCli("decisions " + quoted(runs) + " " + quoted(runs) + " --data " + quoted(data) +
                   " --data " + quoted(data) + " --out " + quoted(dir.path / "twice"),
               dir.path);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(nlohmann::json::parse(
                  slurpFile(dir.path / "twice" / "decisions.json"))["agents"][0]["episodes"],
              2 * x.episodes);
    // --data neither once nor once per run.
    r = runCli("decisions " + quoted(runs) + " " + quoted(runs) + " --data " + quoted(data) +
                   " --data " + quoted(data) + " --data " + quoted(data),
               dir.path);
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("--data given 3 times for 2 runs"), std::string::npos) << r.err;
    // A data folder the run did not play on: an error naming the episode file. Here a copy
    // whose graph lost the first episode's start, then one without the scan.
    {
        const fs::path other = dir.path / "other";
        fs::create_directories(other / "connectivity");
        std::ofstream(other / "scans.txt") << scan << "\n";
        const std::string start = readEpisodeFile(runs / "episodes.jsonl").episodes[0].start;
        const std::string file = scan + "_connectivity.json";
        std::string graph = slurpFile(data / "connectivity" / file);
        graph.replace(graph.find('"' + start + '"'), start.size() + 2, "\"renamed\"");
        std::ofstream(other / "connectivity" / file) << graph;
        r = runCli("decisions " + quoted(runs) + " --data " + quoted(other), dir.path);
        EXPECT_EQ(r.exitCode, 1);
        EXPECT_NE(r.err.find((runs / "episodes.jsonl").string()), std::string::npos) << r.err;
        EXPECT_NE(r.err.find("start '" + start + "' is not a viewpoint"), std::string::npos)
            << r.err;
        std::ofstream(other / "scans.txt") << "elsewhere\n";
        fs::copy_file(data / "connectivity" / file,
                      other / "connectivity" / "elsewhere_connectivity.json");
        r = runCli("decisions " + quoted(runs) + " --data " + quoted(other), dir.path);
        EXPECT_EQ(r.exitCode, 1);
        EXPECT_NE(r.err.find((runs / "episodes.jsonl").string()), std::string::npos) << r.err;
        EXPECT_NE(r.err.find("unknown scan '" + scan + "'"), std::string::npos) << r.err;
    }
    // A run folder without episodes.
    fs::create_directories(dir.path / "empty");
    r = runCli("decisions " + quoted(dir.path / "empty") + " --data " + quoted(data), dir.path);
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("holds no episodes"), std::string::npos) << r.err;
    // A corrupt line in the middle of an episode file: the reader's error, naming the file.
    {
        const fs::path bad = dir.path / "bad.jsonl";
        const std::string text = slurpFile(runs / "episodes.jsonl");
        std::ofstream(bad) << text.substr(0, text.find('\n') + 1) << "{\"agent\": 1}\n"
                           << text.substr(text.find('\n') + 1);
        r = runCli("decisions " + quoted(bad) + " --data " + quoted(data), dir.path);
        EXPECT_EQ(r.exitCode, 1);
        EXPECT_NE(r.err.find("bad.jsonl"), std::string::npos) << r.err;
    }
    // The output may not land in the run folder (an input).
    r = runCli("decisions " + quoted(runs) + " --data " + quoted(data) + " --out " +
                   quoted(runs / "decisions"),
               dir.path);
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_FALSE(fs::exists(runs / "decisions"));
}
