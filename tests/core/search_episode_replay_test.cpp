// Episode replay: a run folder read for a replay (its shards, the challenges its episodes ran,
// what it skipped), the prefix of an episode log after k decisions (path, visited viewpoints,
// last decision) and the cloud points those visits observed, on a run of the simulator.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>

#include "core/errors.h"
#include "core/search/episode_io.h"
#include "core/search/episode_replay.h"
#include "core/search/search_world.h"
#include "core/search/simulator.h"
#include "search_test_world.h"

using namespace proreff;
using namespace proreff::test;
namespace fs = std::filesystem;

namespace {

/// Goes to the scripted nodes in order, then stops.
class ScriptAgent : public Agent {
  public:
    explicit ScriptAgent(std::vector<int> script) : script_(std::move(script)) {}
    std::string name() const override { return "scripted"; }
    void reset(const EpisodeContext&) override { next_ = 0; }
    void observe(int) override {}
    Decision decide(int) override {
        Decision d;
        if (next_ >= script_.size()) {
            d.stop = true;
            return d;
        }
        d.info.mode = "traverse";
        d.info.bestSimilarity = 0.1 * double(next_);
        d.target = script_[next_++];
        return d;
    }

  private:
    std::vector<int> script_;
    size_t next_ = 0;
};

Episode handMade() {
    Episode e;
    e.start = "a";
    e.decisions.resize(3);
    e.decisions[0].passed = {"b", "c"};
    e.decisions[1].passed = {"b"};
    e.decisions[2].passed = {"d"};
    for (int k = 0; k < 3; ++k) e.decisions[size_t(k)].step = k + 1;
    return e;
}

}  // namespace

TEST(EpisodeReplay, PrefixesFollowTheDecisions) {
    const Episode e = handMade();
    EXPECT_EQ(pathPrefix(e, 0), (std::vector<std::string>{"a"}));
    EXPECT_EQ(pathPrefix(e, 1), (std::vector<std::string>{"a", "b", "c"}));
    EXPECT_EQ(pathPrefix(e, 2), (std::vector<std::string>{"a", "b", "c", "b"}));
    EXPECT_EQ(pathPrefix(e, 9), (std::vector<std::string>{"a", "b", "c", "b", "d"}));
    EXPECT_EQ(pathPrefix(e, -4), (std::vector<std::string>{"a"}));
    EXPECT_EQ(visitedPrefix(e, 2), (std::vector<std::string>{"a", "b", "c"}));
    EXPECT_EQ(visitedPrefix(e, 3), (std::vector<std::string>{"a", "b", "c", "d"}));
    EXPECT_EQ(lastDecision(e, 0), nullptr);
    ASSERT_NE(lastDecision(e, 2), nullptr);
    EXPECT_EQ(lastDecision(e, 2)->step, 2);
    EXPECT_EQ(lastDecision(e, 50)->step, 3);
    EXPECT_EQ(clampSteps(e, 7), 3);
}

TEST(EpisodeReplay, LastScoredDecisionSkipsDecisionsWithoutCellScores) {
    Episode e = handMade();
    EXPECT_EQ(lastScoredDecision(e, 3), nullptr);
    e.decisions[0].info.cells.resize(2);
    e.decisions[0].info.cells[1].score = {0.4, 0.5};
    e.decisions[2].info.cells.resize(1);  // logged but unscored (an exploit step)
    EXPECT_EQ(lastScoredDecision(e, 0), nullptr);
    ASSERT_NE(lastScoredDecision(e, 1), nullptr);
    EXPECT_EQ(lastScoredDecision(e, 1)->step, 1);
    ASSERT_NE(lastScoredDecision(e, 3), nullptr);
    EXPECT_EQ(lastScoredDecision(e, 3)->step, 1);
    e.decisions[1].info.cells.resize(1);
    e.decisions[1].info.cells[0].score = {0.2};
    EXPECT_EQ(lastScoredDecision(e, 9)->step, 2);
}

TEST(EpisodeReplay, RangeMaskMarksTheRangesOnly) {
    const auto mask = rangeMask({{1, 3}, {5, 9}}, 7);
    EXPECT_EQ(mask, (std::vector<uint8_t>{0, 1, 1, 0, 0, 1, 1}));
}

TEST(EpisodeReplay, ObservedPointsGrowWithTheSimulatedPathAndMatchTheFullRun) {
    TempDir dir;
    SearchTestWorld w(dir.path() / "data");
    for (int i = 0; i < 4; ++i) w.addViewpoint(2.0 * i, 0);
    for (int i = 0; i < 3; ++i) w.link(i, i + 1);
    for (int v = 0; v < 4; ++v)
        for (int k = 0; k <= v; ++k) w.addPoint(v, {2.f * float(v), 0.5f, 0.2f * float(k)}, 0.f);
    w.write(false);
    const SearchWorld world(w.root(), "mini");
    ScriptAgent agent({2, 3, 0});
    EpisodeOptions options;
    options.tauStop = 2.0;  // never by similarity
    EpisodeRunner runner(world, w.challenge("v0", {"v3"}, "kettle"), agent, options);
    runner.step();
    const Episode one = runner.episode();
    runner.run();
    const Episode& all = runner.episode();
    ASSERT_GE(all.decisions.size(), 2u);
    EXPECT_EQ(pathPrefix(all, 1), one.path);
    EXPECT_EQ(pathPrefix(all, int(all.decisions.size())), all.path);

    size_t previous = 0;
    for (int k = 0; k <= int(all.decisions.size()); ++k) {
        const auto nodes = nodesOf(world, visitedPrefix(all, k), "log");
        const auto mask =
            rangeMask(observedRanges(world, "synth-dino", nodes), world.cloud("synth-dino").size());
        const size_t n = size_t(std::count(mask.begin(), mask.end(), uint8_t(1)));
        EXPECT_GE(n, previous);
        if (k == 1) {
            EXPECT_GT(n, previous) << "the first move observes new points";
        }
        previous = n;
    }
    EXPECT_EQ(previous, world.cloud("synth-dino").size()) << "every viewpoint was visited";
    EXPECT_THROW(nodesOf(world, {"nowhere"}, "log"), DataError);
}

TEST(EpisodeReplay, AReplayOpensWithProreffAndItsBestBaseline) {
    const auto run = [](std::vector<std::pair<std::string, double>> agentSpl) {
        std::vector<Episode> episodes;
        for (const auto& [agent, spl] : agentSpl) {
            Episode e;
            e.agent = agent;
            e.spl = spl;
            episodes.push_back(e);
        }
        return replayOpeningAgents(episodes);
    };
    // The best baseline by mean SPL, not the first in the file; controls and ceilings are no
    // baselines, however well they do.
    EXPECT_EQ(run({{"random", 0.2},
                   {"bfs", 0.3},
                   {"bfs", 0.5},
                   {"qf-dino", 0.35},
                   {"proreff-gt", 0.9},
                   {"proreff-blind", 0.8},
                   {"proreff", 0.1}}),
              (std::vector<std::string>{"proreff", "bfs"}));
    // Without ProReFF: the two best agents, whatever they are; ties by name.
    EXPECT_EQ(run({{"random", 0.2}, {"proreff-blind", 0.6}, {"dfs", 0.4}, {"cow", 0.4}}),
              (std::vector<std::string>{"proreff-blind", "cow"}));
    EXPECT_EQ(run({{"proreff", 0.3}}), (std::vector<std::string>{"proreff"}));
    EXPECT_TRUE(run({}).empty());
}

TEST(EpisodeReplay, ARunFolderReadsEveryShardWithItsChallengesAndSaysWhatItSkipped) {
    TempDir dir;
    const auto episodeOf = [](const std::string& agent, const std::string& challenge,
                              const std::string& scan) {
        Episode e;
        e.agent = agent;
        e.challenge = challenge;
        e.scan = scan;
        e.start = "s-" + challenge;
        e.target = "kettle";
        e.goals = {"g-" + challenge};
        e.multiFloor = challenge == "c2";
        return e;
    };
    const fs::path runs = dir.path() / "runs";
    {
        EpisodeLog a(runs / "episodes.1.jsonl"), b(runs / "episodes.0.jsonl");
        a.append(episodeOf("bfs", "c2", "b1"));
        a.append(episodeOf("bfs", "c1", "b0"));
        b.append(episodeOf("qf-dino", "c1", "b0"));
        b.append(episodeOf("bfs", "c1", "b0"));
    }
    std::ofstream(runs / "notes.jsonl") << "not an episode file\n";
    std::ofstream(runs / "episodes.1.jsonl", std::ios::app) << "\n{\"agent\": \"bf";
    const RunReplay run = readRunReplay(runs);
    ASSERT_EQ(run.episodes.size(), 4u);  // the shards in name order, each in file order
    EXPECT_EQ(run.episodes[0].agent, "qf-dino");
    EXPECT_EQ(run.episodes[2].challenge, "c2");
    ASSERT_EQ(run.challenges.size(), 2u);
    EXPECT_EQ(run.challenges[0].id, "c1");
    EXPECT_EQ(run.challenges[0].scan, "b0");
    EXPECT_EQ(run.challenges[0].start, "s-c1");
    EXPECT_EQ(run.challenges[0].goals, (std::vector<std::string>{"g-c1"}));
    EXPECT_FALSE(run.challenges[0].multiFloor);
    EXPECT_EQ(run.challenges[1].id, "c2");
    EXPECT_TRUE(run.challenges[1].multiFloor);
    ASSERT_EQ(run.notes.size(), 2u);
    EXPECT_NE(run.notes[0].find("episodes.1.jsonl: 1 blank line skipped"), std::string::npos)
        << run.notes[0];
    EXPECT_NE(run.notes[1].find("left out"), std::string::npos) << run.notes[1];

    EXPECT_THROW(readRunReplay(runs / "episodes.0.jsonl"), DataError);  // not a folder
    EXPECT_THROW(readRunReplay(dir.path() / "nowhere"), DataError);
    fs::create_directories(dir.path() / "empty");
    EXPECT_THROW(readRunReplay(dir.path() / "empty"), DataError);
    std::ofstream(dir.path() / "empty" / "episodes.jsonl") << "";
    EXPECT_THROW(readRunReplay(dir.path() / "empty"), DataError);  // a file, no episode
}
