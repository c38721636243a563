// Each baseline's rule on hand-made graphs, and the agent factory.
#include <gtest/gtest.h>

#include <set>

#include "core/errors.h"
#include "core/search/agent_factory.h"
#include "core/search/search_world.h"
#include "core/search/simulator.h"
#include "core/search/success_region.h"
#include "search_test_world.h"

using namespace proreff;
using namespace proreff::test;

namespace {

/// Runs `agent` on `world` from `start`, returning each decision's target (node ids).
std::vector<std::string> targets(const Episode& e) {
    std::vector<std::string> out;
    for (const StepRecord& s : e.decisions) out.push_back(s.to);
    return out;
}

EpisodeOptions steps(int n) {
    EpisodeOptions o;
    o.maxSteps = n;
    return o;
}

/// A star: hub v0 with arms v1 (1 m, then v4 beyond it), v2 (2 m), v3 (3 m).
///        v3
///        |
///  v4 - v1 - v0 - v2
class StarTest : public ::testing::Test {
  protected:
    void SetUp() override {
        w_ = std::make_unique<SearchTestWorld>(dir_.path() / "data");
        w_->addViewpoint(0, 0);   // v0
        w_->addViewpoint(-1, 0);  // v1
        w_->addViewpoint(2, 0);   // v2
        w_->addViewpoint(0, 3);   // v3
        w_->addViewpoint(-2, 0);  // v4
        w_->link(0, 1);
        w_->link(0, 2);
        w_->link(0, 3);
        w_->link(1, 4);
    }
    TempDir dir_;
    std::unique_ptr<SearchTestWorld> w_;
};

}  // namespace

TEST_F(StarTest, BfsVisitsLevelByLevelNearestFirst) {
    w_->write();
    const SearchWorld world(w_->root(), "mini");
    auto agent = createAgent("bfs", {});
    const Episode e = runEpisode(world, w_->challenge("v0", {"v0"}), *agent);
    EXPECT_TRUE(e.success);  // the start is a goal: success before any decision
    EXPECT_EQ(e.steps, 0);
    // No goal reachable in the star (v5 is an island): BFS order v1, v2, v3, v4, then stop.
    SearchTestWorld island(dir_.path() / "island");
    island.addViewpoint(0, 0);
    island.addViewpoint(-1, 0);
    island.addViewpoint(2, 0);
    island.addViewpoint(0, 3);
    island.addViewpoint(-2, 0);
    island.addViewpoint(50, 50);
    island.link(0, 1);
    island.link(0, 2);
    island.link(0, 3);
    island.link(1, 4);
    island.write();
    const SearchWorld iw(island.root(), "mini");
    const Episode b = runEpisode(iw, island.challenge("v0", {"v5"}), *agent);
    EXPECT_EQ(targets(b), (std::vector<std::string>{"v1", "v2", "v3", "v4", ""}));
    EXPECT_EQ(b.stopReason, "agent_stop");
    EXPECT_EQ(b.decisions[0].info.mode, "traverse");
    auto dfs = createAgent("dfs", {});
    const Episode d = runEpisode(iw, island.challenge("v0", {"v5"}), *dfs);
    EXPECT_EQ(targets(d), (std::vector<std::string>{"v1", "v4", "v2", "v3", ""}));
    EXPECT_EQ(d.path, (std::vector<std::string>{"v0", "v1", "v4", "v1", "v0", "v2", "v0", "v3"}));
}

TEST_F(StarTest, RandomGoesToAnyUnvisitedViewpointReproducibly) {
    // The paper's Random: any unvisited viewpoint, not only a neighbour; never one it has seen.
    w_->write();
    const SearchWorld world(w_->root(), "mini");
    auto agent = createAgent("random", {});
    EpisodeOptions o = steps(30);
    o.seed = 3;
    const Episode a = runEpisode(world, w_->challenge("v0", {"v4"}), *agent, o);
    const Episode b = runEpisode(world, w_->challenge("v0", {"v4"}), *agent, o);
    EXPECT_EQ(a.path, b.path);
    std::set<std::string> seen{"v0"};
    for (const StepRecord& s : a.decisions) {
        EXPECT_EQ(s.info.mode, "random");
        EXPECT_FALSE(seen.count(s.to)) << s.to << " was visited already";
        const std::vector<int> leg =
            world.graph().shortestPath(world.graph().nodeOf(s.at), world.graph().nodeOf(s.to));
        for (int n : leg) seen.insert(world.graph().id(n));
    }
    // Over seeds, its first move reaches v4 (two hops away) directly: no one-hop walk can.
    bool farFirst = false;
    std::set<std::string> firsts;
    for (int k = 0; k < 40; ++k) {
        o.seed = 100 + k;
        const Episode e = runEpisode(world, w_->challenge("v0", {"v4"}), *agent, o);
        firsts.insert(e.decisions.at(0).to);
        farFirst = farFirst || e.decisions.at(0).to == "v4";
    }
    EXPECT_TRUE(farFirst);
    EXPECT_EQ(firsts.size(), 4u);  // v1 .. v4 all drawn
    // Everything visited and no goal reachable: it stops.
    SearchTestWorld island(dir_.path() / "island2");
    island.addViewpoint(0, 0);
    island.addViewpoint(1, 0);
    island.addViewpoint(50, 50);
    island.link(0, 1);
    island.write();
    const SearchWorld iw(island.root(), "mini");
    const Episode stuck = runEpisode(iw, island.challenge("v0", {"v2"}), *agent, o);
    EXPECT_EQ(stuck.stopReason, "agent_stop");
    EXPECT_EQ(targets(stuck), (std::vector<std::string>{"v1", ""}));
}

TEST_F(StarTest, QueryFollowerGoesWhereTheBestObservedPointIs) {
    // From v0, points near v3 (0.45) and near v2 (0.35) are seen in both encoders; below the
    // stop threshold. qf goes to v3 first, then v2, then the nearest unvisited (v1, then v4).
    w_->addPoint(0, {0.2f, 2.8f, 1.0f}, 0.45f);
    w_->addPoint(0, {1.8f, 0.1f, 1.0f}, 0.35f);
    w_->write();
    const SearchWorld world(w_->root(), "mini");
    for (const char* name : {"qf-dino", "qf-clip"}) {
        auto agent = createAgent(name, {});
        const Episode e = runEpisode(world, w_->challenge("v0", {"v4"}), *agent);
        EXPECT_EQ(targets(e), (std::vector<std::string>{"v3", "v2", "v1", "v4"})) << name;
        EXPECT_EQ(e.decisions[0].info.mode, "greedy");
        EXPECT_NEAR(e.decisions[0].info.bestSimilarity, 0.45, 0.01);
        EXPECT_NEAR(e.decisions[0].info.goalPoint.y(), 2.8f, 1e-5);
        EXPECT_EQ(e.decisions[2].info.mode, "explore");
        EXPECT_EQ(e.stopReason, "goal");
    }
}

TEST_F(StarTest, QueryFollowerUsesItsOwnEncoder) {
    w_->addPoint(0, {0.2f, 2.8f, 1.0f}, 0.45f, "kettle", "synth-clip");
    w_->addPoint(0, {1.8f, 0.1f, 1.0f}, 0.45f, "kettle", "synth-dino");
    w_->write();
    const SearchWorld world(w_->root(), "mini");
    auto clip = createAgent("qf-clip", {});
    auto dino = createAgent("qf-dino", {});
    EXPECT_EQ(runEpisode(world, w_->challenge("v0", {"v4"}), *clip).decisions[0].to, "v3");
    EXPECT_EQ(runEpisode(world, w_->challenge("v0", {"v4"}), *dino).decisions[0].to, "v2");
}

TEST_F(StarTest, CowGoesToFrontierPointsAboveItsThresholdElseExploresRandomly) {
    w_->addPoint(0, {0.2f, 2.9f, 1.0f}, 0.40f, "kettle", "synth-clip");  // frontier near v3
    w_->addPoint(0, {0.3f, 0.0f, 1.0f}, 0.50f, "kettle", "synth-clip");  // within 1.5 m of v0
    w_->write();
    const SearchWorld world(w_->root(), "mini");
    auto cow = createAgent("cow", {});
    const Episode e = runEpisode(world, w_->challenge("v0", {"v4"}), *cow, steps(3));
    ASSERT_GE(e.decisions.size(), 2u);
    EXPECT_EQ(e.decisions[0].to, "v3");
    EXPECT_EQ(e.decisions[0].info.mode, "frontier");
    EXPECT_NEAR(e.decisions[0].info.goalPoint.y(), 2.9f, 1e-5);
    EXPECT_NEAR(e.decisions[0].info.bestSimilarity, 0.5, 0.01);
    // At v3 nothing is above the threshold: a random step to an unvisited neighbour; v3's only
    // neighbour (v0) is visited, so the nearest unvisited viewpoint instead (v1, via v0).
    EXPECT_EQ(e.decisions[1].info.mode, "explore");
    EXPECT_EQ(e.decisions[1].to, "v1");

    AgentParams high;
    high.cowThreshold = 0.45;
    auto strict = createAgent("cow", high);
    const Episode s = runEpisode(world, w_->challenge("v0", {"v4"}), *strict, steps(1));
    EXPECT_EQ(s.decisions[0].info.mode, "random");
    const std::string to = s.decisions[0].to;
    EXPECT_TRUE(to == "v1" || to == "v2" || to == "v3") << to;
}

TEST(AgentFactory, NamesEncodersAndErrors) {
    EXPECT_EQ(knownAgentNames(),
              (std::vector<std::string>{"random", "bfs", "dfs", "cow", "qf-clip", "qf-dino",
                                        "proreff", "proreff-blind", "proreff-nofield",
                                        "proreff-empirical", "proreff-gt"}));
    for (const std::string& name : knownAgentNames()) {
        // A field, or the empirical ceiling's table.
        if (name == "proreff" || name == "proreff-blind" || name == "proreff-empirical") continue;
        EXPECT_EQ(createAgent(name, {})->name(), name);
    }
    EXPECT_EQ(agentEncoders("qf-dino"), std::vector<std::string>{"dino"});
    EXPECT_EQ(agentEncoders("cow"), std::vector<std::string>{"clip"});
    EXPECT_TRUE(agentEncoders("bfs").empty());
    EXPECT_EQ(agentEncoders("proreff-nofield"), std::vector<std::string>{"dino"});
    EXPECT_EQ(agentEncoders("proreff-gt"), std::vector<std::string>{"dino"});
    try {
        createAgent("astar", {});
        FAIL();
    } catch (const UsageError& e) {
        EXPECT_NE(std::string(e.what()).find("qf-dino"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("astar"), std::string::npos) << e.what();
    }
}

TEST_F(StarTest, SuccessRegionHoldsGoalsAndSpinsThatPassTheStopTest) {
    w_->addPoint(2, {2.2f, 0.1f, 1.0f}, 0.70f);  // v2's spin sees a kettle-like patch
    w_->addPoint(3, {0.1f, 2.9f, 1.0f}, 0.50f);  // v3's best stays below tau_stop
    w_->write();
    const SearchWorld world(w_->root(), "mini");
    const int v4 = world.graph().nodeOf("v4");
    const std::vector<char> region = successRegion(world, "kettle", {v4}, "synth-dino", 0.55);
    EXPECT_EQ(region, (std::vector<char>{0, 0, 1, 0, 1}));
    EXPECT_NEAR(observationBest(world, "synth-dino", world.similarities("synth-dino", "kettle"),
                                world.graph().nodeOf("v3")),
                0.50f, 1e-4f);
    // The simulator applies the same test: arriving at v2 ends the episode.
    auto bfs = createAgent("bfs", {});
    const Episode e = runEpisode(world, w_->challenge("v0", {"v4"}), *bfs);
    EXPECT_TRUE(e.success);
    EXPECT_EQ(e.stopReason, "similarity");
    EXPECT_EQ(e.path.back(), "v2");
    SearchWorldOptions none;
    none.encoders.clear();
    const SearchWorld blind(w_->root(), "mini", none);
    EXPECT_THROW(successRegion(blind, "kettle", {v4}, "synth-dino", 0.55), UsageError);
}
