#include <gtest/gtest.h>

#include <cmath>

#include "core/cluster/angular_wasserstein.h"
#include "core/errors.h"
#include "core/search/proreff_planner.h"
#include "tests/core/search_test_util.h"

namespace proreff {
namespace {

using test::clusterPatch;
using test::Observation;

constexpr int kDim = 16;
const std::vector<int> kKitchen{0, 1, 2};  // the context the predictions describe
const std::vector<int> kBedroom{8, 9, 10};

AgentParams smallParams() {
    AgentParams p;
    p.clusters = 3;
    p.radii = {0.1, 1.0};
    p.seed = 7;
    return p;
}

/// The same prediction summary at both levels: the kitchen mixture.
std::vector<ClusterSummary> kitchenLevels(const AgentParams& p) {
    Rng rng(99);
    const Observation o = clusterPatch(rng, kDim, kKitchen, 300, {0, 0, 0}, 1.0, 0.2);
    KMeansOptions k;
    k.k = p.clusters;
    const ClusterSummary s = summarize(o.rows.data(), o.size(), kDim, k);
    return {s, s};
}

/// A kitchen cell (0, 0, 0) around (1.5, 1.5) and a bedroom cell (1, 0, 0) around (4.5, 1.5).
SemanticMap twoRooms(uint64_t seed = 1) {
    SemanticMapOptions o;
    o.voxel = 0;
    SemanticMap map(kDim, o);
    Rng rng(seed);
    clusterPatch(rng, kDim, kKitchen, 60, {1.5f, 1.5f, 1.f}, 1.0, 0.2).addTo(map);
    clusterPatch(rng, kDim, kBedroom, 60, {4.5f, 1.5f, 1.f}, 1.0, 0.2).addTo(map);
    Eigen::VectorXf q = Eigen::VectorXf::Zero(kDim);
    q(15) = 1;  // nothing looks like the target
    map.setQuery(q);
    return map;
}

TEST(ProreffLevels, FinestLevelWithinEpsilonOfItsRunningBest) {
    const std::vector<double> radii{0.1, 1.0};
    EXPECT_EQ(chooseLevel(radii, {0.50, 0.70}, {0.50, 0.60}, 0.05), 0);
    EXPECT_EQ(chooseLevel(radii, {0.54, 0.70}, {0.50, 0.70}, 0.05), 0);
    EXPECT_EQ(chooseLevel(radii, {0.60, 0.70}, {0.50, 0.70}, 0.05), 1);  // fine level got worse
    EXPECT_EQ(chooseLevel(radii, {0.60, 0.80}, {0.50, 0.70}, 0.05), -1);
    EXPECT_EQ(chooseLevel(radii, {INFINITY, 0.7}, {INFINITY, 0.7}, 0.05), 1);
    EXPECT_EQ(chooseLevel({1.0, 0.1}, {0.5, 0.5}, {0.5, 0.5}, 0.05), 1);  // finest by radius
    EXPECT_EQ(lowestLevel({0.5, 0.7}), 0);
    EXPECT_EQ(lowestLevel({0.7, 0.5}), 1);
    EXPECT_EQ(lowestLevel({0.6, 0.6}), 0);
    EXPECT_EQ(lowestLevel({INFINITY, 0.9}), 1);
    EXPECT_THROW(chooseLevel(radii, {0.5}, {0.5, 0.5}, 0.05), UsageError);
}

TEST(ProreffPlanner, ExploitsTheMostSimilarPointAboveTau) {
    const AgentParams p = smallParams();
    SemanticMap map = twoRooms();
    Eigen::VectorXf q = Eigen::VectorXf::Zero(kDim);
    q(9) = 1;  // the bedroom points drawn around e9 are ~0.98 similar
    map.setQuery(q);
    ProreffPlanner planner(p);
    planner.reset(kitchenLevels(p));
    const PlanResult r = planner.plan(map, {0, 0, 1});
    EXPECT_EQ(r.info.mode, "exploit");
    ASSERT_TRUE(r.goal.valid());
    const MapPointRef best = map.mostSimilar();
    EXPECT_EQ(r.goal.cell, best.cell);
    EXPECT_EQ(r.goal.index, best.index);
    EXPECT_EQ(r.info.bestSimilarity, map.bestSimilarity());  // nothing visited yet
    EXPECT_GT(r.info.bestSimilarity, p.tau);
    EXPECT_EQ(r.info.level, -1);
    EXPECT_TRUE(r.info.levelCosts.empty());

    // Visited points never count: once the bedroom is visited its 0.98 is gone from s*, and the
    // planner consults the field again instead of locking onto a point it has been to.
    map.markVisited({4.5f, 1.5f, 1.5f}, 0.0);
    const PlanResult after = planner.plan(map, {4.5f, 1.5f, 1});
    EXPECT_EQ(after.info.mode, "explore");
    EXPECT_LT(after.info.bestSimilarity, p.tau);
    EXPECT_EQ(after.info.bestSimilarity, map.bestUnvisitedSimilarity());
    EXPECT_GT(map.bestSimilarity(), 0.9f);  // the visited points are still in the map

    AgentParams strict = p;
    strict.tau = 1.5;
    ProreffPlanner explorer(strict);
    explorer.reset(kitchenLevels(strict));
    EXPECT_EQ(explorer.plan(map, {0, 0, 1}).info.mode, "explore");
}

TEST(ProreffPlanner, ExploresTheCellMatchingThePredictionsAndAimsAtItsNearestUnvisitedPoint) {
    const AgentParams p = smallParams();
    SemanticMap map = twoRooms();
    ProreffPlanner planner(p);
    planner.reset(kitchenLevels(p));
    const Eigen::Vector3f at(7, 1.5f, 1);
    const PlanResult r = planner.plan(map, at);
    EXPECT_EQ(r.info.mode, "explore");
    EXPECT_EQ(r.info.level, 0);
    EXPECT_EQ(r.info.chosenCell, 0);  // the kitchen cell
    ASSERT_EQ(r.info.cells.size(), 2u);
    ASSERT_EQ(r.info.cells[0].score.size(), 2u);
    EXPECT_LT(r.info.cells[0].score[0] + 0.5, r.info.cells[1].score[0]);
    EXPECT_EQ(r.info.levelCosts[0], r.info.cells[0].score[0]);
    EXPECT_EQ(r.info.runningBest, r.info.levelCosts);
    EXPECT_EQ(r.info.cells[0].points, 60);
    ASSERT_TRUE(r.goal.valid());
    const MapCell& kitchen = map.cells()[0];
    float nearest = INFINITY;
    for (int i = 0; i < kitchen.size(); ++i)
        nearest = std::min(nearest, (kitchen.position(i) - at).norm());
    EXPECT_FLOAT_EQ((r.info.goalPoint - at).norm(), nearest);
    EXPECT_EQ(r.info.goalPoint, kitchen.position(r.goal.index));
}

TEST(ProreffPlanner, ReclustersOnlyCellsThatChanged) {
    const AgentParams p = smallParams();
    SemanticMap map = twoRooms();
    ProreffPlanner planner(p);
    planner.reset(kitchenLevels(p));
    planner.plan(map, {0, 0, 1});
    EXPECT_EQ(planner.lastReclustered(), 2);
    const PlanResult again = planner.plan(map, {0, 0, 1});
    EXPECT_EQ(planner.lastReclustered(), 0);
    Rng rng(3);
    clusterPatch(rng, kDim, kBedroom, 10, {4.5f, 1.5f, 1.f}, 0.5, 0.2).addTo(map);
    const PlanResult changed = planner.plan(map, {0, 0, 1});
    EXPECT_EQ(planner.lastReclustered(), 1);
    EXPECT_EQ(planner.totalReclustered(), 3);
    EXPECT_EQ(changed.info.cells[0].score, again.info.cells[0].score);  // cached, unchanged
    EXPECT_EQ(changed.info.cells[1].points, 70);
    // Cached scores are the distances of the cells' current summaries to the level summaries.
    const std::vector<ClusterSummary> levels = kitchenLevels(p);
    for (int c = 0; c < 2; ++c) {
        ASSERT_NE(planner.cellSummary(c), nullptr);
        for (size_t l = 0; l < levels.size(); ++l)
            EXPECT_DOUBLE_EQ(changed.info.cells[static_cast<size_t>(c)].score[l],
                             angularWasserstein(levels[l], *planner.cellSummary(c)));
    }
}

TEST(ProreffPlanner, FallbackTakesTheLowestCostOverAllLevelsAndCells) {
    // Level 0 (r = 0.1) predicts a bedroom, level 1 (r = 1.0) a kitchen. Step 1 takes the bedroom
    // at level 0; with bedroom and kitchen visited only an office is left, which resembles the
    // bedroom (two of its three features): both levels are worse than their running best, and
    // the fallback takes level 0, whose cost is the lower one (the coarsest level would be 1).
    const AgentParams p = smallParams();
    SemanticMap map = twoRooms();
    Rng rng(5);
    clusterPatch(rng, kDim, {8, 9, 11}, 60, {7.5f, 1.5f, 1.f}, 1.0, 0.2).addTo(map);
    map.setQuery(Eigen::VectorXf::Unit(kDim, 15));
    KMeansOptions k;
    k.k = p.clusters;
    Rng lr(99);
    const Observation bed = clusterPatch(lr, kDim, kBedroom, 300, {0, 0, 0}, 1.0, 0.2);
    std::vector<ClusterSummary> levels = kitchenLevels(p);
    levels[0] = summarize(bed.rows.data(), bed.size(), kDim, k);
    ProreffPlanner planner(p);
    planner.reset(levels);
    const PlanResult first = planner.plan(map, {0, 0, 1});
    ASSERT_EQ(first.info.mode, "explore");
    ASSERT_EQ(first.info.level, 0);
    ASSERT_EQ(first.info.chosenCell, 1);  // the bedroom
    map.markVisited({4.5f, 1.5f, 1.5f}, 0.0);
    map.markVisited({1.5f, 1.5f, 1.5f}, 0.0);
    const PlanResult second = planner.plan(map, {4.5f, 1.5f, 1});
    ASSERT_EQ(second.info.mode, "fallback");
    EXPECT_EQ(second.info.chosenCell, 2);
    EXPECT_LT(second.info.levelCosts[0], second.info.levelCosts[1]);
    EXPECT_EQ(second.info.level, 0);
    // Line by line: the chosen (level, cell) is the minimum over every scored cell and level.
    double lowest = INFINITY;
    for (const auto& cell : second.info.cells)
        for (double s : cell.score) lowest = std::min(lowest, s);
    EXPECT_EQ(second.info.cells[2].score[size_t(second.info.level)], lowest);
}

TEST(ProreffPlanner, RunningBestAndEpsilonFallBack) {
    const AgentParams p = smallParams();
    SemanticMap map = twoRooms();
    ProreffPlanner planner(p);
    planner.reset(kitchenLevels(p));
    const PlanResult first = planner.plan(map, {0, 0, 1});
    ASSERT_EQ(first.info.chosenCell, 0);
    map.markVisited({1.5f, 1.5f, 1.5f}, 0.0);  // the kitchen cell is now visited
    ASSERT_TRUE(map.cellVisited(0));
    const PlanResult second = planner.plan(map, {0, 0, 1});
    EXPECT_TRUE(second.info.cells[0].score.empty());  // visited cells are not scored
    EXPECT_EQ(second.info.chosenCell, 1);
    // Only the bedroom is left: much worse than the best seen at every level.
    EXPECT_GT(second.info.levelCosts[0], first.info.levelCosts[0] + p.epsilon);
    EXPECT_EQ(second.info.runningBest, first.info.levelCosts);
    EXPECT_EQ(second.info.mode, "fallback");
    EXPECT_EQ(second.info.level, lowestLevel(second.info.levelCosts));

    AgentParams lenient = p;  // a huge epsilon keeps the finest level
    lenient.epsilon = 10;
    ProreffPlanner tolerant(lenient);
    tolerant.reset(kitchenLevels(lenient));
    SemanticMap fresh = twoRooms();
    tolerant.plan(fresh, {0, 0, 1});
    fresh.markVisited({1.5f, 1.5f, 1.5f}, 0.0);
    const PlanResult kept = tolerant.plan(fresh, {0, 0, 1});
    EXPECT_EQ(kept.info.mode, "explore");
    EXPECT_EQ(kept.info.level, 0);
}

TEST(ProreffPlanner, NoScoreableCellMeansFallbackWithoutGoal) {
    AgentParams p = smallParams();
    p.clusters = 3;
    SemanticMapOptions o;
    o.voxel = 0;
    SemanticMap map(kDim, o);
    Rng rng(2);
    clusterPatch(rng, kDim, kKitchen, 2, {1.5f, 1.5f, 1.f}, 1.0, 0.2).addTo(map);  // < K points
    map.setQuery(Eigen::VectorXf::Unit(kDim, 15));
    ProreffPlanner planner(p);
    planner.reset(kitchenLevels(p));
    const PlanResult r = planner.plan(map, {0, 0, 1});
    EXPECT_EQ(r.info.mode, "fallback");
    EXPECT_FALSE(r.goal.valid());
    EXPECT_TRUE(std::isnan(r.info.goalPoint.x()));
    EXPECT_EQ(r.info.chosenCell, -1);
    EXPECT_TRUE(std::isinf(r.info.levelCosts[0]));
}

TEST(ProreffPlanner, DeterministicInTheSeed) {
    const AgentParams p = smallParams();
    auto run = [&](uint64_t seed) {
        AgentParams q = p;
        q.seed = seed;
        SemanticMap map = twoRooms();
        ProreffPlanner planner(q);
        planner.reset(kitchenLevels(q));
        return planner.plan(map, {0, 0, 1}).info;
    };
    const DecisionInfo a = run(7), b = run(7);
    ASSERT_EQ(a.cells.size(), b.cells.size());
    for (size_t c = 0; c < a.cells.size(); ++c) EXPECT_EQ(a.cells[c].score, b.cells[c].score);
    EXPECT_EQ(a.chosenCell, b.chosenCell);
    EXPECT_EQ(a.goalPoint, b.goalPoint);
}

TEST(ProreffPredictions, FibonacciSphereAndOneSummaryPerQueryAndRadius) {
    const Eigen::Matrix3Xf s = fibonacciSphere(200, 0.7);
    ASSERT_EQ(s.cols(), 200);
    for (int i = 0; i < s.cols(); ++i) EXPECT_NEAR(s.col(i).norm(), 0.7f, 1e-5);
    EXPECT_NEAR(s.rowwise().mean().norm(), 0.f, 0.01f);  // evenly spread

    AgentParams p = smallParams();
    p.sphereOffsets = 100;
    const FieldModel field(kDim, 3);
    PredictionCache cache;
    const Eigen::VectorXf q = Eigen::VectorXf::Unit(kDim, 2);
    const std::vector<ClusterSummary> levels = cache.levels(field, q, p);
    ASSERT_EQ(levels.size(), 2u);
    EXPECT_EQ(levels[0].centroids.rows(), 3);
    EXPECT_EQ(levels[0].centroids.cols(), kDim);
    EXPECT_EQ(cache.computed(), 2);
    cache.levels(field, q, p);
    EXPECT_EQ(cache.computed(), 2);
    cache.summary(field, Eigen::VectorXf::Unit(kDim, 3), 0.1, p);
    EXPECT_EQ(cache.computed(), 3);
    EXPECT_THROW(cache.summary(field, Eigen::VectorXf::Unit(8, 0), 0.1, p), UsageError);
}

}  // namespace
}  // namespace proreff
