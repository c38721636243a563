#include <gtest/gtest.h>

#include "tests/real_data.h"

#include "core/world/connectivity.h"
#include "core/world/floors.h"
#include "core/world/graph_stats.h"
#include "tests/core/world_test_util.h"

using namespace proreff;
using namespace proreff::test;

TEST(WorldGraphStats, QuantileInterpolatesLikeNumpy) {
    EXPECT_EQ(quantile({}, 0.5), 0.0);
    EXPECT_DOUBLE_EQ(quantile({4, 1, 3, 2}, 0.5), 2.5);
    EXPECT_DOUBLE_EQ(quantile({4, 1, 3, 2}, 0.9), 3.7);
    EXPECT_DOUBLE_EQ(quantile({5}, 0.9), 5.0);
    EXPECT_DOUBLE_EQ(quantile({1, 2, 3}, 0.0), 1.0);
    EXPECT_DOUBLE_EQ(quantile({1, 2, 3}, 1.0), 3.0);
}

TEST(WorldGraphStats, HandMadeGraph) {
    // Path v0 - v1 - v2 (lengths 3, 4) and an isolated v3; v4 excluded; v3 on a second floor.
    auto v = makeViewpoints({{0, 0, 1.5}, {3, 0, 1.5}, {3, 4, 1.5}, {9, 9, 4.5}, {0, 1, 1.5}});
    link(v, 0, 1);
    link(v, 1, 2);
    link(v, 2, 4);
    v[4].included = false;
    v[3].height = 1.9;
    const GraphStats s = computeGraphStats("hand", v, {0, 0, 0, 1, 7});
    EXPECT_EQ(s.scan, "hand");
    EXPECT_EQ(s.viewpoints, 5);
    EXPECT_EQ(s.included, 4);
    EXPECT_EQ(s.edges, 2);
    EXPECT_EQ(s.components, 2);
    EXPECT_EQ(s.floors, 2);  // the excluded viewpoint's floor 7 does not count
    EXPECT_DOUBLE_EQ(s.meanEdge, 3.5);
    EXPECT_DOUBLE_EQ(s.medianEdge, 3.5);
    EXPECT_DOUBLE_EQ(s.p90Edge, 3.9);
    EXPECT_DOUBLE_EQ(s.meanDegree, 1.0);  // degrees 1 2 1 0
    EXPECT_DOUBLE_EQ(s.medianDegree, 1.0);
    EXPECT_DOUBLE_EQ(s.meanHeight, (1.5 * 3 + 1.9) / 4);
    EXPECT_THROW(computeGraphStats("hand", v, {0, 0}), std::invalid_argument);
}

TEST(WorldGraphStats, SummaryPoolsOverBuildings) {
    GraphStats a, b;
    a.included = 10, a.edges = 20, a.floors = 1, a.components = 1, a.meanHeight = 1.0;
    a.edgeLengths = {1, 1};
    a.medianDegree = 4;
    b.included = 30, b.edges = 30, b.floors = 2, b.components = 3, b.meanHeight = 2.0;
    b.edgeLengths = {4};
    b.medianDegree = 2;
    const auto sum = summarizeGraphStats({a, b});
    EXPECT_EQ(sum.buildings, 2);
    EXPECT_DOUBLE_EQ(sum.medianIncluded, 20);
    EXPECT_EQ(sum.minIncluded, 10);
    EXPECT_EQ(sum.maxIncluded, 30);
    EXPECT_EQ(sum.floorHistogram, (std::map<int, int>{{1, 1}, {2, 1}}));
    EXPECT_EQ(sum.multiComponentBuildings, 1);
    EXPECT_DOUBLE_EQ(sum.meanEdge, 2.0);
    EXPECT_DOUBLE_EQ(sum.medianEdge, 1.0);
    EXPECT_DOUBLE_EQ(sum.meanDegree, 2.0 * 50 / 40);
    EXPECT_DOUBLE_EQ(sum.medianOfMedianDegree, 3.0);
    EXPECT_DOUBLE_EQ(sum.meanHeight, (10 * 1.0 + 30 * 2.0) / 40);
    EXPECT_EQ(summarizeGraphStats({}).buildings, 0);
}

TEST(WorldGraphStats, RealDataSummaryMatchesPublishedFigures) {
    PROREFF_REQUIRE_REAL_DATA();
    std::vector<GraphStats> stats;
    for (const auto& file : realConnectivityFiles()) {
        const auto v = readConnectivity(file);
        stats.push_back(computeGraphStats(file.stem().string(), v, inferFloors(v)));
    }
    const auto sum = summarizeGraphStats(stats);
    EXPECT_EQ(sum.buildings, 72);
    // Published over the 90 buildings: mean 2.27, median 2.06, p90 3.83 m; degree 4.06; 1.49 m.
    EXPECT_NEAR(sum.meanEdge, 2.27, 0.1);
    EXPECT_NEAR(sum.medianEdge, 2.06, 0.1);
    EXPECT_NEAR(sum.p90Edge, 3.83, 0.2);
    EXPECT_NEAR(sum.meanDegree, 4.06, 0.2);
    EXPECT_NEAR(sum.meanHeight, 1.49, 0.05);
    EXPECT_GT(sum.medianIncluded, 60);
    EXPECT_LT(sum.medianIncluded, 150);
    EXPECT_EQ(sum.minIncluded, 8);
    EXPECT_EQ(sum.maxIncluded, 348);
    std::printf(
        "[ figures  ] median included %.1f (q %.1f/%.1f), edge mean %.3f median %.3f p90 %.3f, "
        "degree %.3f, height %.3f, multi-component %d\n",
        sum.medianIncluded, sum.q1Included, sum.q3Included, sum.meanEdge, sum.medianEdge,
        sum.p90Edge, sum.meanDegree, sum.meanHeight, sum.multiComponentBuildings);
}
