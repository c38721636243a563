// The search world (graph, floors, goals, point ranges, text queries) and the episode simulator
// (shortest-path moves, observations, success tests, stop reasons, SPL) on hand-made buildings.
#include <gtest/gtest.h>

#include <cmath>

#include "core/errors.h"
#include "core/search/episode_metrics.h"
#include "core/search/search_world.h"
#include "core/search/simulator.h"
#include "scripted_agent.h"
#include "search_test_world.h"

using namespace proreff;
using namespace proreff::test;
namespace fs = std::filesystem;

namespace {

/// A line v0 - v1 - v2 - v3 - v4 (2 m apart) and an island v5; a kettle beside v4.
class SimulatorTest : public ::testing::Test {
  protected:
    void SetUp() override {
        world_ = std::make_unique<SearchTestWorld>(dir_.path() / "data");
        for (int i = 0; i < 5; ++i) world_->addViewpoint(2.0 * i, 0);
        world_->addViewpoint(0, 20);
        for (int i = 0; i < 4; ++i) world_->link(i, i + 1);
        world_->addObject("kettle", {8.5, 0, 0.9});
    }
    SearchWorld open() {
        world_->write();
        return SearchWorld(world_->root(), "mini");
    }
    TempDir dir_;
    std::unique_ptr<SearchTestWorld> world_;
};

}  // namespace

TEST_F(SimulatorTest, WorldHoldsGraphFloorsGoalsRangesAndQueries) {
    world_->addPoint(2, {4, 1, 1}, 0.4f);
    world_->addPoint(2, {4, -1, 1}, 0.2f);
    const SearchWorld w = open();
    EXPECT_EQ(w.graph().nodeCount(), 6);
    EXPECT_EQ(w.floors(), std::vector<int>(6, 0));
    ASSERT_EQ(w.goalNodes().count("kettle"), 1u);
    EXPECT_EQ(w.goalNodes().at("kettle"), (std::vector<int>{4}));  // 0.5 m away; v3 is 2.5 m
    EXPECT_EQ(w.categories(), std::vector<std::string>{"kettle"});
    // Every node's range: its background point, plus two at v2; ranges tile the cloud in order.
    size_t next = 0;
    for (int n = 0; n < 6; ++n) {
        const PointRange r = w.observation("synth-dino", n);
        EXPECT_EQ(r.begin, next);
        EXPECT_EQ(r.size(), n == 2 ? 3u : 1u);
        next = r.end;
    }
    EXPECT_EQ(next, w.cloud("synth-dino").size());
    const Eigen::VectorXf& q = w.textQuery("synth-dino", "kettle");
    EXPECT_NEAR(q.norm(), 1.0f, 1e-5);
    EXPECT_EQ(&q, &w.textQuery("synth-dino", "kettle"));  // cached
    EXPECT_EQ(w.textQuery("synth-clip", "kettle").size(), 512);
    const auto sims = w.similarities("synth-dino", "kettle");
    const PointRange r2 = w.observation("synth-dino", 2);
    EXPECT_NEAR(sims[r2.begin], 0.0f, 0.01);
    EXPECT_NEAR(sims[r2.begin + 1], 0.4f, 0.01);
    EXPECT_NEAR(sims[r2.begin + 2], 0.2f, 0.01);
    EXPECT_THROW(w.cloud("synth-other"), UsageError);
}

TEST_F(SimulatorTest, UnknownScanIsAUsageErrorAndAForeignCloudADataError) {
    world_->write();
    EXPECT_THROW(SearchWorld(world_->root(), "nope"), UsageError);
    // A cloud written for other viewpoints names its meta.json.
    auto viewpoints = readConnectivity(connectivityPath(world_->root(), "mini"));
    viewpoints[3].id = "renamed";
    writeConnectivity(connectivityPath(world_->root(), "mini"), viewpoints);
    try {
        SearchWorld w(world_->root(), "mini");
        FAIL() << "no error";
    } catch (const DataError& e) {
        EXPECT_NE(std::string(e.what()).find("meta.json"), std::string::npos) << e.what();
    }
}

TEST_F(SimulatorTest, NonContiguousViewpointPointsAreReported) {
    world_->write();
    // Rewrite the dino cloud with v1's points split in two runs.
    const fs::path dir = featureDir(world_->root(), "mini", "synth-dino");
    const StoredFeatureCloud stored(dir);
    FeatureMeta meta = stored.meta();
    meta.points = 0;
    FeatureCloud cloud;
    cloud.dim = stored.dim();
    std::vector<float> e(size_t(stored.dim()));
    const int32_t order[] = {0, 1, 2, 1, 3, 4, 5};
    for (int32_t v : order) {
        stored.embedding(0, e.data());
        cloud.append(Eigen::Vector3f::Zero(), e.data(), v, 0);
    }
    {
        FeatureCloudWriter writer(dir.string() + "_new", meta);
        writer.append(cloud);
        writer.finish();
    }
    fs::remove_all(dir);
    fs::rename(dir.string() + "_new", dir);
    try {
        SearchWorld w(world_->root(), "mini");
        FAIL() << "no error";
    } catch (const DataError& err) {
        EXPECT_NE(std::string(err.what()).find("not contiguous"), std::string::npos) << err.what();
    }
}

TEST_F(SimulatorTest, AMoveFollowsTheShortestPathAndObservesEveryViewpointPassed) {
    const SearchWorld w = open();
    ScriptedAgent agent({4});
    const Episode e = runEpisode(w, world_->challenge("v0", {"v4"}), agent);
    EXPECT_EQ(e.path, (std::vector<std::string>{"v0", "v1", "v2", "v3", "v4"}));
    EXPECT_EQ(agent.observed, (std::vector<int>{0, 1, 2, 3, 4}));
    EXPECT_TRUE(e.success);
    EXPECT_EQ(e.stopReason, "goal");
    EXPECT_EQ(e.steps, 1);
    EXPECT_DOUBLE_EQ(e.pathLength, 8.0);
    EXPECT_DOUBLE_EQ(e.shortest, 8.0);
    EXPECT_DOUBLE_EQ(e.spl, 1.0);
    ASSERT_EQ(e.decisions.size(), 1u);
    EXPECT_EQ(e.decisions[0].at, "v0");
    EXPECT_EQ(e.decisions[0].to, "v4");
    EXPECT_EQ(e.decisions[0].passed, (std::vector<std::string>{"v1", "v2", "v3", "v4"}));
    EXPECT_GE(e.decisions[0].info.milliseconds, 0.0);
}

TEST_F(SimulatorTest, DetoursCountAlongEdgesAndRevisitsAreNotObservedAgain) {
    const SearchWorld w = open();
    ScriptedAgent agent({2, 0, 4});
    const Episode e = runEpisode(w, world_->challenge("v1", {"v4"}), agent);
    EXPECT_EQ(e.path, (std::vector<std::string>{"v1", "v2", "v1", "v0", "v1", "v2", "v3", "v4"}));
    EXPECT_EQ(agent.observed, (std::vector<int>{1, 2, 0, 3, 4}));
    EXPECT_EQ(agent.decisionsAt, (std::vector<int>{1, 2, 0}));
    EXPECT_DOUBLE_EQ(e.pathLength, 2.0 + 4.0 + 8.0);
    EXPECT_DOUBLE_EQ(e.shortest, 6.0);
    EXPECT_DOUBLE_EQ(e.spl, 6.0 / 14.0);
    EXPECT_EQ(e.steps, 3);
}

TEST_F(SimulatorTest, PassingAGoalEndsTheMoveThere) {
    const SearchWorld w = open();
    ScriptedAgent agent({4});
    const Episode e = runEpisode(w, world_->challenge("v0", {"v2", "v4"}), agent);
    EXPECT_EQ(e.path.back(), "v2");
    EXPECT_EQ(e.decisions[0].to, "v4");
    EXPECT_EQ(e.decisions[0].passed, (std::vector<std::string>{"v1", "v2"}));
    EXPECT_DOUBLE_EQ(e.spl, 1.0);
}

TEST_F(SimulatorTest, AnObservationAboveTauStopSucceedsAndOneBelowDoesNot) {
    world_->addPoint(2, {4, 1, 1}, 0.6f);
    world_->addPoint(1, {2, 1, 1}, 0.5f);
    const SearchWorld w = open();
    ScriptedAgent agent({4});
    const Episode e = runEpisode(w, world_->challenge("v0", {"v4"}), agent);
    EXPECT_TRUE(e.success);
    EXPECT_EQ(e.stopReason, "similarity");
    EXPECT_EQ(e.path.back(), "v2");
    EXPECT_DOUBLE_EQ(e.spl, 1.0);             // shortest 8 m, but the episode ended after 4 m
    EXPECT_DOUBLE_EQ(e.shortestRegion, 4.0);  // v2's spin passes the stop test
    EXPECT_DOUBLE_EQ(e.splRegion, 1.0);
    // A detour to the similarity stop: the paper's SPL still 1 (8 m walked, 8 m to the goal),
    // the second SPL 4 / 8.
    ScriptedAgent detour({1, 0, 2});
    const Episode d = runEpisode(w, world_->challenge("v0", {"v4"}), detour);
    EXPECT_EQ(d.stopReason, "similarity");
    EXPECT_DOUBLE_EQ(d.pathLength, 8.0);
    EXPECT_DOUBLE_EQ(d.spl, 1.0);
    EXPECT_DOUBLE_EQ(d.splRegion, 0.5);
    EpisodeOptions strict;
    strict.tauStop = 0.65;
    const Episode f = runEpisode(w, world_->challenge("v0", {"v4"}), agent, strict);
    EXPECT_EQ(f.stopReason, "goal");
    EXPECT_DOUBLE_EQ(f.shortestRegion, 8.0);  // only the goal is in the region
    EXPECT_DOUBLE_EQ(f.splRegion, f.spl);
    // The stop test is in the DINO space: a CLIP-only high similarity does not stop.
    world_ = std::make_unique<SearchTestWorld>(dir_.path() / "clip");
    for (int i = 0; i < 3; ++i) world_->addViewpoint(2.0 * i, 0);
    world_->link(0, 1);
    world_->link(1, 2);
    world_->addPoint(1, {2, 1, 1}, 0.9f, "kettle", "synth-clip");
    world_->write();
    const SearchWorld clip(world_->root(), "mini");
    ScriptedAgent again({2});
    EXPECT_EQ(runEpisode(clip, world_->challenge("v0", {"v2"}), again).stopReason, "goal");
}

TEST_F(SimulatorTest, MaxStepsWastedStepsAndAgentStop) {
    const SearchWorld w = open();
    ScriptedAgent wasteful(std::vector<int>(10, 0));  // the current node every time
    EpisodeOptions options;
    options.maxSteps = 7;
    const Episode e = runEpisode(w, world_->challenge("v0", {"v4"}), wasteful, options);
    EXPECT_EQ(e.steps, 7);
    EXPECT_EQ(e.stopReason, "max_steps");
    EXPECT_FALSE(e.success);
    EXPECT_EQ(e.path, std::vector<std::string>{"v0"});
    EXPECT_EQ(wasteful.observed, std::vector<int>{0});
    EXPECT_DOUBLE_EQ(e.spl, 0.0);

    ScriptedAgent unreachable({5, 99, 1});  // an island, an unknown node, then a real move
    const Episode u = runEpisode(w, world_->challenge("v0", {"v4"}), unreachable);
    EXPECT_EQ(u.steps, 4);
    EXPECT_EQ(u.stopReason, "agent_stop");
    EXPECT_EQ(u.path, (std::vector<std::string>{"v0", "v1"}));
    EXPECT_TRUE(u.decisions[0].passed.empty());
    EXPECT_EQ(u.decisions[0].to, "v5");
    EXPECT_TRUE(u.decisions[1].passed.empty());
    EXPECT_EQ(u.decisions[3].info.mode, "stop");
    EXPECT_FALSE(u.success);
}

TEST_F(SimulatorTest, StepperAndSeeds) {
    const SearchWorld w = open();
    ScriptedAgent agent({1, 2, 3, 4});
    const Challenge c = world_->challenge("v0", {"v4"});
    EpisodeOptions options;
    options.seed = 11;
    EpisodeRunner runner(w, c, agent, options);
    EXPECT_FALSE(runner.done());
    EXPECT_EQ(runner.current(), 0);
    runner.step();
    EXPECT_EQ(runner.current(), 1);
    EXPECT_EQ(runner.episode().steps, 1);
    runner.run();
    EXPECT_TRUE(runner.done());
    runner.step();  // no-op
    EXPECT_EQ(runner.episode().steps, 4);
    EXPECT_EQ(agent.context_.seed, runner.episode().seed);
    EXPECT_EQ(agent.context_.seed, episodeSeed(11, c.id, "scripted"));
    EXPECT_EQ(agent.context_.startNode, 0);
    EXPECT_EQ(agent.context_.challenge->target, "kettle");
    EXPECT_NE(episodeSeed(11, c.id, "a"), episodeSeed(11, c.id, "b"));
    EXPECT_NE(episodeSeed(11, "x", "a"), episodeSeed(11, "y", "a"));
    EXPECT_NE(episodeSeed(11, "x", "a"), episodeSeed(12, "x", "a"));
}

TEST_F(SimulatorTest, BadChallengesAreNamed) {
    const SearchWorld w = open();
    ScriptedAgent agent({});
    Challenge c = world_->challenge("nowhere", {"v4"});
    try {
        EpisodeRunner r(w, c, agent);
        FAIL();
    } catch (const UsageError& e) {
        EXPECT_NE(std::string(e.what()).find("mini-0"), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("nowhere"), std::string::npos);
    }
    c = world_->challenge("v0", {"v9"});
    EXPECT_THROW(EpisodeRunner(w, c, agent), UsageError);
    c = world_->challenge("v0", {"v4"});
    c.scan = "other";
    EXPECT_THROW(EpisodeRunner(w, c, agent), UsageError);
}

TEST_F(SimulatorTest, MetricsRecomputedFromTheGraph) {
    const SearchWorld w = open();
    ScriptedAgent agent({2, 0, 4});
    const Episode e = runEpisode(w, world_->challenge("v1", {"v4"}), agent);
    const EpisodeMetrics m = recomputeMetrics(w.graph(), e);
    EXPECT_DOUBLE_EQ(m.pathLength, e.pathLength);
    EXPECT_DOUBLE_EQ(m.shortest, e.shortest);
    EXPECT_DOUBLE_EQ(m.spl, e.spl);
    Episode broken = e;
    broken.path = {"v0", "v3"};
    EXPECT_THROW(recomputeMetrics(w.graph(), broken), UsageError);
    EXPECT_DOUBLE_EQ(successWeightedPathLength(true, 3, 6), 0.5);
    EXPECT_DOUBLE_EQ(successWeightedPathLength(true, 3, 2), 1.0);
    EXPECT_DOUBLE_EQ(successWeightedPathLength(false, 3, 3), 0.0);
    EXPECT_DOUBLE_EQ(successWeightedPathLength(true, INFINITY, 3), 0.0);
}
