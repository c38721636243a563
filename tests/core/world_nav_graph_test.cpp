#include <gtest/gtest.h>

#include "tests/real_data.h"

#include <chrono>
#include <cmath>
#include <limits>
#include <thread>

#include "core/world/connectivity.h"
#include "core/world/nav_graph.h"
#include "tests/core/world_test_util.h"

using namespace proreff;
using namespace proreff::test;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// Three components once v3 (excluded) is dropped: {v0,v1,v2}, {v4,v5,v6}, {v7}.
std::vector<Viewpoint> handMadeGraph() {
    auto v = makeViewpoints({{0, 0, 1.5},
                             {3, 0, 1.5},
                             {3, 4, 1.5},
                             {10, 0, 1.5},
                             {20, 0, 1.5},
                             {20, 2, 1.5},
                             {20, 12, 1.5},
                             {40, 0, 1.5}});
    link(v, 0, 1);
    link(v, 1, 2);
    link(v, 2, 3);  // through the excluded viewpoint: not an edge
    link(v, 3, 4);
    link(v, 4, 5);
    v[3].included = false;
    v[7].unobstructed[7] = true;  // self-link: ignored
    v[5].unobstructed[6] = true;  // one-sided: an edge, counted as asymmetric
    v[6].unobstructed[5] = false;
    return v;
}

/// All-pairs distances by Floyd-Warshall on the graph's own edges.
std::vector<std::vector<double>> floydWarshall(const NavGraph& g) {
    const int n = g.nodeCount();
    std::vector<std::vector<double>> d(n, std::vector<double>(n, kInf));
    for (int i = 0; i < n; ++i) d[i][i] = 0;
    for (const auto& e : g.edges()) d[e.a][e.b] = d[e.b][e.a] = e.length;
    for (int k = 0; k < n; ++k)
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j) d[i][j] = std::min(d[i][j], d[i][k] + d[k][j]);
    return d;
}

}  // namespace

TEST(WorldNavGraph, NodesAreIncludedViewpoints) {
    const auto v = handMadeGraph();
    const NavGraph g(v);
    EXPECT_EQ(g.nodeCount(), 7);
    EXPECT_EQ(g.nodeOf("v3"), -1);
    EXPECT_EQ(g.nodeOf("nope"), -1);
    EXPECT_EQ(g.nodeOf("v4"), 3);
    EXPECT_EQ(g.nodeOfFileIndex(3), -1);
    EXPECT_EQ(g.nodeOfFileIndex(4), 3);
    EXPECT_EQ(g.nodeOfFileIndex(99), -1);
    EXPECT_EQ(g.nodeOfFileIndex(-1), -1);
    for (int node = 0; node < g.nodeCount(); ++node) {
        EXPECT_EQ(g.nodeOf(g.id(node)), node);
        EXPECT_EQ(g.nodeOfFileIndex(g.fileIndex(node)), node);
        EXPECT_EQ(g.position(node), v[g.fileIndex(node)].position());
    }
}

TEST(WorldNavGraph, EdgesComponentsAndDegrees) {
    const NavGraph g(handMadeGraph());
    EXPECT_EQ(g.edgeCount(), 4);  // 0-1, 1-2, 4-5, 5-6
    EXPECT_EQ(g.asymmetricPairs(), 1);
    EXPECT_EQ(g.componentCount(), 3);
    EXPECT_EQ(g.componentLabels(), (std::vector<int>{0, 0, 0, 1, 1, 1, 2}));
    EXPECT_EQ(g.degrees(), (std::vector<int>{1, 2, 1, 1, 2, 1, 0}));
    EXPECT_DOUBLE_EQ(g.edgeLength(0, 1), 3.0);
    EXPECT_DOUBLE_EQ(g.edgeLength(2, 1), 4.0);
    EXPECT_EQ(g.edgeLength(0, 2), kInf);
    EXPECT_TRUE(g.adjacent(4, 5));
    EXPECT_FALSE(g.adjacent(2, 3));
    ASSERT_EQ(g.neighbours(1).size(), 2u);
    EXPECT_EQ(g.neighbours(1)[0].node, 0);
    EXPECT_EQ(g.neighbours(1)[1].node, 2);
    auto lengths = g.edgeLengths();
    std::sort(lengths.begin(), lengths.end());
    EXPECT_EQ(lengths, (std::vector<double>{2, 3, 4, 10}));
}

TEST(WorldNavGraph, ComponentsSplitWhereExcludedViewpointBridged) {
    auto v = handMadeGraph();
    link(v, 5, 6);
    link(v, 2, 4);
    link(v, 7, 0);
    const NavGraph g(v);
    EXPECT_EQ(g.componentCount(), 1);
    EXPECT_EQ(g.asymmetricPairs(), 0);
    for (int label : g.componentLabels()) EXPECT_EQ(label, 0);
}

TEST(WorldNavGraph, ShortestPathsOnHandMadeGraph) {
    const NavGraph g(handMadeGraph());
    EXPECT_EQ(g.shortestPath(0, 2), (std::vector<int>{0, 1, 2}));
    EXPECT_EQ(g.shortestPath(2, 0), (std::vector<int>{2, 1, 0}));
    EXPECT_EQ(g.shortestPath(1, 1), (std::vector<int>{1}));
    EXPECT_TRUE(g.shortestPath(0, 3).empty());
    EXPECT_TRUE(g.shortestPath(6, 0).empty());
    EXPECT_DOUBLE_EQ(g.distance(0, 2), 7.0);
    const auto d = g.distancesFrom(3);
    EXPECT_EQ(d, (std::vector<double>{kInf, kInf, kInf, 0, 2, 12, kInf}));
    EXPECT_DOUBLE_EQ(g.pathLength({0, 1, 2}), 7.0);
    EXPECT_DOUBLE_EQ(g.pathLength({0, 1, 1, 2}), 7.0);
    EXPECT_EQ(g.pathLength({4}), 0.0);
    EXPECT_EQ(g.pathLength({}), 0.0);
    EXPECT_THROW(g.pathLength({0, 2}), std::invalid_argument);
    EXPECT_THROW(g.pathLength({0, 1, 17}), std::invalid_argument);
    EXPECT_THROW(g.pathLength({-1}), std::invalid_argument);
    EXPECT_THROW(g.distancesFrom(7), std::out_of_range);
    EXPECT_THROW(g.shortestPath(0, -1), std::out_of_range);
}

TEST(WorldNavGraph, ShortestPathsMatchFloydWarshallOnRealGraph) {
    PROREFF_REQUIRE_REAL_DATA();
    // The largest real graph (348 nodes, 4 components).
    const NavGraph g(readConnectivity(realConnectivityFile("B6ByNegPMKs")));
    ASSERT_EQ(g.nodeCount(), 348);
    EXPECT_EQ(g.componentCount(), 4);
    const auto expected = floydWarshall(g);
    int unreachable = 0;
    for (int a = 0; a < g.nodeCount(); ++a) {
        const auto row = g.distancesFrom(a);
        for (int b = 0; b < g.nodeCount(); ++b) {
            if (std::isinf(expected[a][b])) {
                ASSERT_TRUE(std::isinf(row[b])) << a << " " << b;
                ASSERT_EQ(g.componentLabels()[a] == g.componentLabels()[b], false);
                ++unreachable;
                continue;
            }
            ASSERT_NEAR(row[b], expected[a][b], 1e-9) << a << " " << b;
        }
        for (int b = 0; b < g.nodeCount(); b += 7) {
            const auto path = g.shortestPath(a, b);
            if (std::isinf(expected[a][b])) {
                EXPECT_TRUE(path.empty());
                continue;
            }
            ASSERT_FALSE(path.empty());
            EXPECT_EQ(path.front(), a);
            EXPECT_EQ(path.back(), b);
            EXPECT_NEAR(g.pathLength(path), expected[a][b], 1e-9);
        }
    }
    EXPECT_GT(unreachable, 0);
}

TEST(WorldNavGraph, CachedRowsAreThreadSafeAndFast) {
    PROREFF_REQUIRE_REAL_DATA();
    const NavGraph g(readConnectivity(realConnectivityFile("B6ByNegPMKs")));
    const auto start = std::chrono::steady_clock::now();
    std::vector<std::thread> threads;
    std::vector<double> sums(4, 0);
    for (int t = 0; t < 4; ++t)
        threads.emplace_back([&, t] {
            for (int a = 0; a < g.nodeCount(); ++a)
                for (double x : g.distanceRow((a + 91 * t) % g.nodeCount()))
                    if (std::isfinite(x)) sums[t] += x;
        });
    for (auto& thread : threads) thread.join();
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    for (int t = 1; t < 4; ++t) EXPECT_NEAR(sums[t], sums[0], 1e-6 * sums[0]);
    EXPECT_LT(seconds, 2.0) << "all-pairs on 348 nodes took " << seconds << " s";
    std::printf("[ figures  ] all-pairs Dijkstra, 348 nodes, 4 threads: %.1f ms\n", seconds * 1e3);

    const auto t0 = std::chrono::steady_clock::now();
    double total = 0;
    for (int k = 0; k < 100000; ++k) total += g.distance(k % 348, (k * 7) % 348);
    const double cached =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_GT(total, 0);
    std::printf("[ figures  ] cached distance lookup: %.1f ns\n", cached / 1e5 * 1e9);
}

TEST(WorldNavGraph, CopiesShareTheGraph) {
    const NavGraph original(handMadeGraph());
    const NavGraph copy = original;
    EXPECT_EQ(copy.distance(0, 2), original.distance(0, 2));
    NavGraph empty;
    EXPECT_EQ(empty.nodeCount(), 0);
    EXPECT_EQ(empty.componentCount(), 0);
    EXPECT_THROW(empty.distancesFrom(0), std::out_of_range);
}

TEST(WorldNavGraph, RealGraphsHaveRealEdgeAndDegreeFigures) {
    PROREFF_REQUIRE_REAL_DATA();
    double lengthSum = 0;
    long edges = 0, nodes = 0;
    for (const auto& file : realConnectivityFiles()) {
        const NavGraph g(readConnectivity(file));
        EXPECT_EQ(g.asymmetricPairs(), 0) << file;
        for (double length : g.edgeLengths()) {
            EXPECT_GE(length, 0.0) << file;  // some real links join near-duplicate viewpoints
            EXPECT_LT(length, 15.0) << file;
            lengthSum += length;
        }
        edges += g.edgeCount();
        nodes += g.nodeCount();
        int degreeSum = 0;
        for (int d : g.degrees()) degreeSum += d;
        EXPECT_EQ(degreeSum, 2 * g.edgeCount());
    }
    const double meanEdge = lengthSum / static_cast<double>(edges);
    const double meanDegree = 2.0 * static_cast<double>(edges) / static_cast<double>(nodes);
    EXPECT_GT(meanEdge, 2.0);
    EXPECT_LT(meanEdge, 2.5);
    EXPECT_GT(meanDegree, 3.5);
    EXPECT_LT(meanDegree, 4.6);
    std::printf("[ figures  ] 72 real graphs: mean edge %.3f m, mean degree %.3f\n", meanEdge,
                meanDegree);
}
