#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/errors.h"
#include "core/io/float16.h"
#include "core/search/semantic_map.h"
#include "tests/core/search_test_util.h"

namespace proreff {
namespace {

using test::basis;
using test::Observation;

SemanticMapOptions cubes(double voxel) {
    SemanticMapOptions o;
    o.voxel = voxel;
    return o;
}

TEST(SemanticMap, VoxelMergeKeepsRunningMeanRenormalisedAndCount) {
    SemanticMap map(4, cubes(0.1));
    Observation a;
    a.push({0.51f, 0.52f, 1.01f}, basis(4, 0));
    a.push({0.55f, 0.58f, 1.03f}, basis(4, 1));  // same 0.1 m voxel
    a.addTo(map);
    ASSERT_EQ(map.size(), 1u);
    EXPECT_EQ(map.addedPoints(), 2u);
    const MapCell& c = map.cells()[0];
    EXPECT_EQ(c.counts[0], 2u);
    float e[4];
    map.embedding({0, 0}, e);
    EXPECT_NEAR(e[0], std::sqrt(0.5f), 1e-3);
    EXPECT_NEAR(e[1], std::sqrt(0.5f), 1e-3);
    EXPECT_NEAR(c.position(0).x(), 0.53f, 1e-5);
    EXPECT_NEAR(c.position(0).y(), 0.55f, 1e-5);

    Observation b;  // a second e0: the mean of (e0, e1, e0) is (2, 1) / 3, normalised
    b.push({0.59f, 0.51f, 1.09f}, basis(4, 0));
    b.addTo(map);
    ASSERT_EQ(map.size(), 1u);
    EXPECT_EQ(c.counts[0], 3u);
    map.embedding({0, 0}, e);
    EXPECT_NEAR(e[0], 2 / std::sqrt(5.f), 2e-3);
    EXPECT_NEAR(e[1], 1 / std::sqrt(5.f), 2e-3);
    EXPECT_NEAR(std::sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2] + e[3] * e[3]), 1.f, 1e-3);
    EXPECT_NEAR(c.position(0).x(), (0.51f + 0.55f + 0.59f) / 3, 1e-5);
}

TEST(SemanticMap, VoxelZeroKeepsEveryPointAndOtherVoxelsStayApart) {
    Observation o;
    for (int i = 0; i < 3; ++i) o.push({0.5f, 0.5f, 1.f}, basis(4, i));
    SemanticMap keepAll(4, cubes(0.0));
    o.addTo(keepAll);
    EXPECT_EQ(keepAll.size(), 3u);

    Observation apart;
    apart.push({0.05f, 0.05f, 1.05f}, basis(4, 0));
    apart.push({0.15f, 0.05f, 1.05f}, basis(4, 1));
    SemanticMap merged(4, cubes(0.1));
    apart.addTo(merged);
    EXPECT_EQ(merged.size(), 2u);
}

TEST(SemanticMap, CellsAreCubesOrStoreysOfFloors) {
    SemanticMap map(4, cubes(0.0));
    EXPECT_EQ(map.cellKey({-0.1f, 3.2f, 5.9f}), Eigen::Vector3i(-1, 1, 1));
    SemanticMapOptions floors = cubes(0.0);
    floors.floorHeights = {0.0, 3.2};
    SemanticMap storeys(4, floors);
    EXPECT_EQ(storeys.floorOf(-0.2), 0);
    EXPECT_EQ(storeys.floorOf(2.95), 1);  // within the slack below floor 1
    EXPECT_EQ(storeys.floorOf(2.8), 0);
    EXPECT_EQ(storeys.cellKey({1.f, 1.f, 5.5f}), Eigen::Vector3i(0, 0, 1));
}

TEST(SemanticMap, VisitsReachHorizontalRadiusOnTheSameFloorAndLaterPoints) {
    SemanticMapOptions o = cubes(0.0);
    o.floorHeights = {0.0, 3.0};
    SemanticMap map(4, o);
    Observation a;
    a.push({1.4f, 0.f, 0.5f}, basis(4, 0));  // 1.4 m: visited
    a.push({1.6f, 0.f, 0.5f}, basis(4, 0));  // 1.6 m: not
    a.push({0.f, 1.0f, 2.6f}, basis(4, 0));  // high on floor 0: visited
    a.push({0.f, 0.5f, 3.5f}, basis(4, 0));  // floor 1 above: not
    a.addTo(map);
    map.markVisited({0.f, 0.f, 1.5f}, 0.0);
    auto visitedAt = [&](const Eigen::Vector3f& p) {
        for (const MapCell& c : map.cells())
            for (int i = 0; i < c.size(); ++i)
                if ((c.position(i) - p).norm() < 1e-5) return bool(c.visited[size_t(i)]);
        ADD_FAILURE() << "no point at " << p.transpose();
        return false;
    };
    EXPECT_TRUE(visitedAt({1.4f, 0.f, 0.5f}));
    EXPECT_FALSE(visitedAt({1.6f, 0.f, 0.5f}));
    EXPECT_TRUE(visitedAt({0.f, 1.0f, 2.6f}));
    EXPECT_FALSE(visitedAt({0.f, 0.5f, 3.5f}));
    EXPECT_EQ(map.visitedPoints(), 2u);

    Observation later;  // near the visited viewpoint, in an existing and in a new cell
    later.push({-0.5f, -0.5f, 0.2f}, basis(4, 1));
    later.push({0.5f, 0.5f, 0.2f}, basis(4, 1));
    later.push({0.5f, 0.5f, 4.0f}, basis(4, 1));  // other floor
    later.addTo(map);
    EXPECT_TRUE(visitedAt({-0.5f, -0.5f, 0.2f}));
    EXPECT_TRUE(visitedAt({0.5f, 0.5f, 0.2f}));
    EXPECT_FALSE(visitedAt({0.5f, 0.5f, 4.0f}));
    EXPECT_EQ(map.visitedPoints(), 4u);
}

TEST(SemanticMap, WithoutFloorsVisitsSpanTheStoreyAboveTheFloorHeight) {
    SemanticMap map(4, cubes(0.0));
    Observation a;
    a.push({0.f, 0.f, -0.2f}, basis(4, 0));  // within the slack
    a.push({0.f, 0.f, 2.4f}, basis(4, 0));   // below floor + 2.5
    a.push({0.f, 0.f, 2.6f}, basis(4, 0));   // above
    a.addTo(map);
    map.markVisited({0.f, 0.f, 1.5f}, 0.0);
    EXPECT_EQ(map.visitedPoints(), 2u);
}

TEST(SemanticMap, CellIsVisitedAtEightyPercentOfItsPoints) {
    for (int inside : {7, 8}) {
        SemanticMap map(4, cubes(0.0));
        Observation o;
        for (int i = 0; i < 10; ++i)  // cell (0, 0, 0); `inside` of them within 1.5 m of (0.2, 0.2)
            o.push({i < inside ? 0.2f + 0.1f * i : 2.9f, i < inside ? 0.2f : 2.9f, 1.f},
                   basis(4, 0));
        o.addTo(map);
        ASSERT_EQ(map.cells().size(), 1u);
        EXPECT_FALSE(map.cellVisited(0));
        map.markVisited({0.2f, 0.2f, 1.5f}, 0.0);
        EXPECT_EQ(map.cells()[0].visitedCount, inside);
        EXPECT_EQ(map.cellVisited(0), inside >= 8) << inside;
    }
}

TEST(SemanticMap, VersionsChangeOnlyForCellsWhosePointsChange) {
    SemanticMap map(4, cubes(0.1));
    Observation o;
    o.push({0.5f, 0.5f, 0.5f}, basis(4, 0));
    o.push({4.5f, 0.5f, 0.5f}, basis(4, 1));
    o.addTo(map);
    ASSERT_EQ(map.cells().size(), 2u);
    const uint64_t a0 = map.cells()[0].version, b0 = map.cells()[1].version;
    Observation merge;  // merges into cell 0's voxel: cell 0 changes
    merge.push({0.52f, 0.52f, 0.52f}, basis(4, 2));
    merge.addTo(map);
    EXPECT_GT(map.cells()[0].version, a0);
    EXPECT_EQ(map.cells()[1].version, b0);
    const uint64_t a1 = map.cells()[0].version;
    map.markVisited({0.5f, 0.5f, 1.5f}, 0.0);
    EXPECT_EQ(map.cells()[0].version, a1);
}

TEST(SemanticMap, SimilarityCacheEqualsAFullRescan) {
    Rng rng(5);
    const int dim = 16;
    SemanticMap map(dim, cubes(0.25));
    Eigen::VectorXf q(dim);
    for (int e = 0; e < dim; ++e) q(e) = float(rng.normal(0, 1));
    auto rescanCheck = [&] {
        const Eigen::VectorXf u = q.normalized();
        std::vector<float> e(dim);
        float best = -INFINITY;
        for (size_t c = 0; c < map.cells().size(); ++c)
            for (int i = 0; i < map.cells()[c].size(); ++i) {
                map.embedding({int(c), i}, e.data());
                const float s = Eigen::Map<Eigen::VectorXf>(e.data(), dim).dot(u);
                ASSERT_NEAR(map.cells()[c].similarity[size_t(i)], s, 1e-6);
                best = std::max(best, s);
            }
        EXPECT_NEAR(map.bestSimilarity(), best, 1e-6);
        const MapPointRef m = map.mostSimilar();
        ASSERT_TRUE(m.valid());
        EXPECT_EQ(map.cells()[size_t(m.cell)].similarity[size_t(m.index)], map.bestSimilarity());
    };
    auto randomObservation = [&](int n) {
        Observation o;
        for (int i = 0; i < n; ++i)
            o.push({float(rng.uniform(0, 4)), float(rng.uniform(0, 4)), float(rng.uniform(0, 2))},
                   test::nearAxes(rng, dim, {0, 1, 2, 3}, i, 1.0));
        return o;
    };
    randomObservation(300).addTo(map);
    map.setQuery(q);  // query after the points
    rescanCheck();
    for (int step = 0; step < 3; ++step) {  // points (many merging) after the query
        randomObservation(400).addTo(map);
        rescanCheck();
    }
    EXPECT_LT(map.size(), map.addedPoints());
}

TEST(SemanticMap, BadObservationsAreRejectedWhole) {
    SemanticMap map(4, cubes(0.1));
    Observation bad;
    bad.push({0.f, 0.f, 0.f}, basis(4, 0));
    bad.push({NAN, 0.f, 0.f}, basis(4, 0));
    EXPECT_THROW(bad.addTo(map), UsageError);
    Observation zero;
    zero.push({0.f, 0.f, 0.f}, basis(4, 0));
    zero.push({1.f, 0.f, 0.f}, std::vector<float>(4, 0.f));
    EXPECT_THROW(zero.addTo(map), UsageError);
    EXPECT_EQ(map.size(), 0u);
    EXPECT_THROW(map.setQuery(Eigen::VectorXf::Zero(4)), UsageError);
    EXPECT_THROW(map.setQuery(Eigen::VectorXf::Ones(3)), UsageError);
    SemanticMapOptions o;
    o.cellSize = 0;
    EXPECT_THROW(SemanticMap(4, o), UsageError);
}

}  // namespace
}  // namespace proreff

namespace proreff {

TEST(SemanticMap, AddingOnSeveralThreadsGivesTheMapOfOnePass) {
    // Large observations (many cells, voxels hit several times within one observation and across
    // them, a query and visits set) built on one thread and on two: the same cells, points and
    // values to the bit.
    const int dim = 32;
    std::mt19937 rng(9);
    std::uniform_real_distribution<float> u(0.f, 9.f), h(0.f, 2.6f);
    std::normal_distribution<float> g(0.f, 1.f);
    std::vector<std::vector<float>> pos(3);
    std::vector<std::vector<uint16_t>> emb(3);
    for (int o = 0; o < 3; ++o) {
        const size_t n = 3 * SemanticMap::kParallelAddPoints;
        for (size_t i = 0; i < n; ++i) {
            pos[size_t(o)].insert(pos[size_t(o)].end(), {u(rng), u(rng), h(rng)});
            for (int e = 0; e < dim; ++e) emb[size_t(o)].push_back(floatToHalf(g(rng)));
        }
    }
    Eigen::VectorXf q(dim);
    for (int e = 0; e < dim; ++e) q(e) = g(rng);
    std::vector<SemanticMap> maps;
    for (int threads : {1, 2}) {
        SemanticMapOptions o;
        o.voxel = 0.3;  // coarse: many merges
        o.cellSize = 2.0;
        o.threads = threads;
        SemanticMap& m = maps.emplace_back(dim, o);
        m.setQuery(q);
        for (int k = 0; k < 3; ++k) {
            m.add(pos[size_t(k)].data(), emb[size_t(k)].data(), pos[size_t(k)].size() / 3);
            m.markVisited({float(2 * k + 1), 2.f, 1.5f}, 0.0);
        }
    }
    ASSERT_EQ(maps[0].cells().size(), maps[1].cells().size());
    ASSERT_GT(maps[0].cells().size(), 10u);
    EXPECT_EQ(maps[0].size(), maps[1].size());
    EXPECT_LT(maps[0].size(), maps[0].addedPoints()) << "the test should merge";
    for (size_t c = 0; c < maps[0].cells().size(); ++c) {
        const MapCell &a = maps[0].cells()[c], &b = maps[1].cells()[c];
        ASSERT_EQ(a.key, b.key);
        EXPECT_EQ(a.positions, b.positions);
        ASSERT_EQ(a.embeddings.size(), b.embeddings.size());
        EXPECT_TRUE(std::equal(a.embeddings.data(), a.embeddings.data() + a.embeddings.size(),
                               b.embeddings.data()));
        EXPECT_EQ(a.sumNorm, b.sumNorm);
        EXPECT_EQ(a.counts, b.counts);
        EXPECT_EQ(a.visited, b.visited);
        EXPECT_EQ(a.similarity, b.similarity);
        EXPECT_EQ(a.version, b.version);
        EXPECT_EQ(a.argMaxUnvisited, b.argMaxUnvisited);
    }
}

}  // namespace proreff
