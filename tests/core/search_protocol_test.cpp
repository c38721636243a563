// The protocol's stated choices (EpisodeOptions step, observe, stopTest) on a hand-made line of
// viewpoints: what T counts and where a move is cut, which viewpoints a move observes, and the
// patch or image stop test (with the success region it defines); the defaults are the benchmark
// as it ran before the choices existed.
#include <gtest/gtest.h>

#include <cmath>

#include "core/errors.h"
#include "core/search/episode_io.h"
#include "core/search/episode_protocol.h"
#include "core/search/search_world.h"
#include "core/search/simulator.h"
#include "core/search/success_region.h"
#include "scripted_agent.h"
#include "search_test_world.h"

using namespace proreff;
using namespace proreff::test;

namespace {

EpisodeOptions protocol(StepCount step, ObserveRule observe, StopTest stopTest,
                        int maxSteps = 100) {
    EpisodeOptions o;
    o.step = step;
    o.observe = observe;
    o.stopTest = stopTest;
    o.maxSteps = maxSteps;
    return o;
}

EpisodeOptions edge(int maxSteps) {
    return protocol(StepCount::Edge, ObserveRule::Path, StopTest::Patch, maxSteps);
}

/// A line v0 - v1 - v2 - v3 - v4, 2 m apart.
class ProtocolTest : public ::testing::Test {
  protected:
    void SetUp() override {
        world_ = std::make_unique<SearchTestWorld>(dir_.path() / "data");
        for (int i = 0; i < 5; ++i) world_->addViewpoint(2.0 * i, 0);
        for (int i = 0; i < 4; ++i) world_->link(i, i + 1);
    }
    SearchWorld open() {
        world_->write(false);
        SearchWorldOptions o;
        o.goals = false;
        return SearchWorld(world_->root(), "mini", o);
    }
    Episode run(const SearchWorld& w, std::vector<int> script, std::vector<std::string> goals,
                const EpisodeOptions& options = {}, std::vector<int>* observed = nullptr) {
        ScriptedAgent agent(std::move(script));
        Episode e = runEpisode(w, world_->challenge("v0", std::move(goals)), agent, options);
        if (observed) *observed = agent.observed;
        return e;
    }
    TempDir dir_;
    std::unique_ptr<SearchTestWorld> world_;
};

}  // namespace

TEST(ProtocolNames, RoundTripAndDefaults) {
    EXPECT_EQ(protocolNames<StepCount>(), (std::vector<std::string>{"decision", "edge"}));
    EXPECT_EQ(protocolNames<ObserveRule>(), (std::vector<std::string>{"path", "destination"}));
    EXPECT_EQ(protocolNames<StopTest>(), (std::vector<std::string>{"patch", "image"}));
    for (StepCount v : {StepCount::Decision, StepCount::Edge})
        EXPECT_EQ(parseProtocol<StepCount>(protocolName(v)), v);
    for (ObserveRule v : {ObserveRule::Path, ObserveRule::Destination})
        EXPECT_EQ(parseProtocol<ObserveRule>(protocolName(v)), v);
    for (StopTest v : {StopTest::Patch, StopTest::Image})
        EXPECT_EQ(parseProtocol<StopTest>(protocolName(v)), v);
    const EpisodeOptions defaults;
    EXPECT_EQ(protocolName(defaults.step), "decision");
    EXPECT_EQ(protocolName(defaults.observe), "path");
    EXPECT_EQ(protocolName(defaults.stopTest), "patch");
    try {
        parseProtocol<StepCount>("edges");
        FAIL() << "no error";
    } catch (const UsageError& e) {
        EXPECT_NE(std::string(e.what()).find("'edges' is not one of decision, edge"),
                  std::string::npos)
            << e.what();
    }
}

TEST_F(ProtocolTest, EdgeCountsEveryEdgeMovedAndDecisionOnePerDecision) {
    const SearchWorld w = open();
    std::vector<int> observed;
    const Episode d = run(w, {4}, {"v4"});
    EXPECT_EQ(d.steps, 1);
    const Episode e = run(w, {4}, {"v4"}, edge(100), &observed);
    EXPECT_EQ(e.steps, 4);
    EXPECT_TRUE(e.success);
    EXPECT_EQ(e.stopReason, "goal");
    EXPECT_DOUBLE_EQ(e.pathLength, 8.0);
    EXPECT_EQ(observed, (std::vector<int>{0, 1, 2, 3, 4}));
    ASSERT_EQ(e.decisions.size(), 1u);
    EXPECT_EQ(e.decisions[0].step, 1);  // the decision's number, not the steps spent
    // The arrival on the budget's last edge still succeeds.
    const Episode last = run(w, {4}, {"v4"}, edge(4));
    EXPECT_EQ(last.stopReason, "goal");
    EXPECT_EQ(last.steps, 4);
    // Two moves: 2 + 2 edges; the stop that follows moves none and costs one.
    const Episode two = run(w, {2, 4}, {"v3"}, edge(100));
    EXPECT_EQ(two.stopReason, "goal");  // v3 passed on the second move
    EXPECT_EQ(two.steps, 3);
    ASSERT_EQ(two.decisions.size(), 2u);
    EXPECT_EQ(two.decisions[1].step, 2);
    const Episode stopped = run(w, {2, 0}, {"v4"}, edge(100));
    EXPECT_EQ(stopped.stopReason, "agent_stop");
    EXPECT_EQ(stopped.steps, 2 + 2 + 1);
    EXPECT_EQ(run(w, {2, 0}, {"v4"}).steps, 3);  // decision: 3 decisions
}

TEST_F(ProtocolTest, EdgeBudgetCutsTheMoveWhereItRunsOut) {
    const SearchWorld w = open();
    std::vector<int> observed;
    const Episode e = run(w, {4}, {"v4"}, edge(2), &observed);
    EXPECT_FALSE(e.success);
    EXPECT_EQ(e.stopReason, "max_steps");
    EXPECT_EQ(e.steps, 2);
    EXPECT_EQ(e.path, (std::vector<std::string>{"v0", "v1", "v2"}));
    EXPECT_DOUBLE_EQ(e.pathLength, 4.0);
    ASSERT_EQ(e.decisions.size(), 1u);
    EXPECT_EQ(e.decisions[0].to, "v4");
    EXPECT_EQ(e.decisions[0].passed, (std::vector<std::string>{"v1", "v2"}));
    EXPECT_EQ(observed, (std::vector<int>{0, 1, 2}));
    // The same decision under the decision count reaches the goal with T = 2.
    EpisodeOptions decisions;
    decisions.maxSteps = 2;
    EXPECT_EQ(run(w, {4}, {"v4"}, decisions).stopReason, "goal");
    // A second move cut after one edge of its two.
    const Episode second = run(w, {2, 4}, {"v4"}, edge(3));
    EXPECT_EQ(second.stopReason, "max_steps");
    EXPECT_EQ(second.path.back(), "v3");
    EXPECT_DOUBLE_EQ(second.pathLength, 6.0);
    // Under destination the viewpoint where the cut move ends is not observed.
    const Episode cut =
        run(w, {4}, {"v2"}, protocol(StepCount::Edge, ObserveRule::Destination, StopTest::Patch, 2),
            &observed);
    EXPECT_EQ(cut.stopReason, "max_steps");
    EXPECT_EQ(cut.path.back(), "v2");
    EXPECT_FALSE(cut.success);
    EXPECT_EQ(observed, std::vector<int>{0});
    // Wasted steps cost one each, so an agent naming its own viewpoint still runs out.
    const Episode wasted = run(w, std::vector<int>(10, 0), {"v4"}, edge(3));
    EXPECT_EQ(wasted.steps, 3);
    EXPECT_EQ(wasted.stopReason, "max_steps");
    EXPECT_EQ(wasted.decisions.size(), 3u);
    EXPECT_EQ(wasted.path, std::vector<std::string>{"v0"});
}

TEST_F(ProtocolTest, DestinationObservesAndTestsOnlyTheDecidedViewpoint) {
    world_->addPoint(1, {2, 1, 1}, 0.9f);  // a similarity stop at v1 under path
    const SearchWorld w = open();
    std::vector<int> observed;
    const EpisodeOptions destination =
        protocol(StepCount::Decision, ObserveRule::Destination, StopTest::Patch);
    // Path: the first viewpoint passed stops it.
    const Episode p = run(w, {4}, {"v2", "v4"}, {}, &observed);
    EXPECT_EQ(p.stopReason, "similarity");
    EXPECT_EQ(p.path.back(), "v1");
    EXPECT_EQ(observed, (std::vector<int>{0, 1}));
    // Destination: neither v1's similarity nor the goal v2 on the way counts; v4 (a goal) does.
    const Episode d = run(w, {4}, {"v2", "v4"}, destination, &observed);
    EXPECT_EQ(d.stopReason, "goal");
    EXPECT_EQ(d.path, (std::vector<std::string>{"v0", "v1", "v2", "v3", "v4"}));
    EXPECT_DOUBLE_EQ(d.pathLength, 8.0);
    EXPECT_EQ(observed, (std::vector<int>{0, 4}));
    EXPECT_EQ(d.decisions[0].passed, (std::vector<std::string>{"v1", "v2", "v3", "v4"}));
    // A goal only passed is no success; deciding to go back to it is.
    const Episode passed = run(w, {4}, {"v2"}, destination, &observed);
    EXPECT_FALSE(passed.success);
    EXPECT_EQ(passed.stopReason, "agent_stop");
    EXPECT_EQ(observed, (std::vector<int>{0, 4}));
    const Episode back = run(w, {4, 2}, {"v2"}, destination, &observed);
    EXPECT_EQ(back.stopReason, "goal");
    EXPECT_DOUBLE_EQ(back.pathLength, 12.0);
    EXPECT_DOUBLE_EQ(back.spl, 4.0 / 12.0);
    EXPECT_EQ(observed, (std::vector<int>{0, 4, 2}));
}

TEST_F(ProtocolTest, ImageStopTestUsesEachRigImagesMeanEmbedding) {
    // v2: one patch very similar to the query among five that are not, all in image 1: the
    // patch test fires there, the image's mean is far below tau_stop. v3: image 2 of three
    // similar patches passes both tests.
    world_->addPoint(2, {4, 1, 1}, 0.9f);
    for (int k = 0; k < 5; ++k) world_->addPoint(2, {4, -1, float(k)}, 0.0f);
    for (int k = 0; k < 3; ++k) world_->addPoint(3, {6, 1, float(k)}, 0.7f, "kettle", "", 2);
    const SearchWorld w = open();

    const ImageEmbeddings& images = w.imageEmbeddings("synth-dino");
    EXPECT_EQ(&images, &w.imageEmbeddings("synth-dino"));  // cached
    EXPECT_EQ(images.images(0).size(), 1u);                // the background point's image
    EXPECT_EQ(images.images(2).size(), 2u);
    EXPECT_EQ(images.images(3).size(), 2u);
    EXPECT_EQ(images.first.back(), images.values.size() / size_t(images.dim));
    for (size_t i = 0; i < images.first.back(); ++i)
        EXPECT_NEAR(Eigen::Map<const Eigen::VectorXf>(images.image(i), images.dim).norm(), 1.0f,
                    1e-4);
    const Eigen::VectorXf& query = w.textQuery("synth-dino", "kettle");
    const auto similarity = w.similarities("synth-dino", "kettle");
    EXPECT_GT(observationBest(w, "synth-dino", similarity, 2), 0.85f);
    EXPECT_LT(imageBest(w, "synth-dino", query, 2), 0.5f);
    EXPECT_GT(imageBest(w, "synth-dino", query, 3), 0.7f);
    EXPECT_NEAR(imageBest(w, "synth-dino", query, 0), 0.0f, 0.01);
    EXPECT_FLOAT_EQ(SpinScorer(w, "synth-dino", "kettle", StopTest::Patch)(2),
                    observationBest(w, "synth-dino", similarity, 2));
    EXPECT_FLOAT_EQ(SpinScorer(w, "synth-dino", "kettle", StopTest::Image)(3),
                    imageBest(w, "synth-dino", query, 3));
    EXPECT_THROW(SpinScorer(w, "synth-other", "kettle", StopTest::Image), UsageError);

    // The success region follows the test.
    EXPECT_EQ(successRegion(w, "kettle", {4}, "synth-dino", 0.55),
              (std::vector<char>{0, 0, 1, 1, 1}));
    EXPECT_EQ(successRegion(w, "kettle", {4}, "synth-dino", 0.55, StopTest::Image),
              (std::vector<char>{0, 0, 0, 1, 1}));

    const EpisodeOptions image = protocol(StepCount::Decision, ObserveRule::Path, StopTest::Image);
    const Episode p = run(w, {4}, {"v4"});
    EXPECT_EQ(p.stopReason, "similarity");
    EXPECT_EQ(p.path.back(), "v2");
    EXPECT_DOUBLE_EQ(p.shortestRegion, 4.0);
    const Episode i = run(w, {4}, {"v4"}, image);
    EXPECT_EQ(i.stopReason, "similarity");
    EXPECT_EQ(i.path.back(), "v3");
    EXPECT_DOUBLE_EQ(i.shortestRegion, 6.0);
    EXPECT_DOUBLE_EQ(i.splRegion, 1.0);
    // Above v3's image too, only the goal stops it, and the region is the goal alone.
    EpisodeOptions strict = image;
    strict.tauStop = 0.95;
    const Episode s = run(w, {4}, {"v4"}, strict);
    EXPECT_EQ(s.stopReason, "goal");
    EXPECT_DOUBLE_EQ(s.shortestRegion, 8.0);
}

TEST_F(ProtocolTest, DefaultsGiveTheEpisodeOfTheDefaultConstructedOptions) {
    world_->addPoint(3, {6, 1, 1}, 0.6f);
    world_->addPoint(2, {4, 1, 1}, 0.5f);
    const SearchWorld w = open();
    const auto line = [](Episode e) {
        for (StepRecord& r : e.decisions) r.info.milliseconds = 0;
        return formatEpisode(e);
    };
    // Detours, a wasted step, revisits, then the similarity stop at v3.
    const std::vector<int> script{2, 0, 0, 1, 4};
    const EpisodeOptions stated = protocol(StepCount::Decision, ObserveRule::Path, StopTest::Patch);
    const Episode implicit = run(w, script, {"v4"});
    const Episode explicitDefaults = run(w, script, {"v4"}, EpisodeOptions{});
    const Episode named = run(w, script, {"v4"}, stated);
    EXPECT_EQ(line(implicit), line(explicitDefaults));
    EXPECT_EQ(line(implicit), line(named));
    // What the benchmark did before the choices existed.
    EXPECT_EQ(implicit.stopReason, "similarity");
    EXPECT_EQ(implicit.steps, 5);
    EXPECT_EQ(implicit.path,
              (std::vector<std::string>{"v0", "v1", "v2", "v1", "v0", "v1", "v2", "v3"}));
    EXPECT_DOUBLE_EQ(implicit.pathLength, 14.0);
    EXPECT_DOUBLE_EQ(implicit.shortestRegion, 6.0);
    // The other step count and observe rule change this episode; an image of one patch is
    // that patch, so here the image test does not.
    EXPECT_NE(line(run(w, script, {"v4"}, edge(100))), line(implicit));
    EXPECT_NE(line(run(w, script, {"v4"},
                       protocol(StepCount::Decision, ObserveRule::Destination, StopTest::Patch))),
              line(implicit));
    EXPECT_EQ(line(run(w, script, {"v4"},
                       protocol(StepCount::Decision, ObserveRule::Path, StopTest::Image))),
              line(implicit));
}
