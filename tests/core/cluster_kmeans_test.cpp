// Spherical K-means: planted clusters, determinism, re-seeding, errors, the float16 path.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <set>
#include <stdexcept>
#include <string>

#include "core/cluster/spherical_kmeans.h"
#include "core/io/float16.h"
#include "tests/core/cluster_test_util.h"

using namespace proreff;
using proreff::test::plantedClusters;

namespace {

/// True when found and planted labels define the same partition (a bijection between labels).
bool samePartition(const std::vector<int>& found, const std::vector<int>& planted) {
    std::map<int, int> fwd, back;
    for (size_t i = 0; i < found.size(); ++i) {
        auto [f, fNew] = fwd.emplace(planted[i], found[i]);
        auto [b, bNew] = back.emplace(found[i], planted[i]);
        if (f->second != found[i] || b->second != planted[i]) return false;
    }
    return true;
}

std::string thrownMessage(const std::function<void()>& fn) {
    try {
        fn();
    } catch (const std::invalid_argument& e) {
        return e.what();
    }
    return "(nothing thrown)";
}

}  // namespace

TEST(ClusterKMeans, RecoversPlantedClustersExactly) {
    const auto s = plantedClusters(6, 80, 48, 0.3, 7);
    KMeansOptions o;
    o.k = 6;
    const KMeansResult r = sphericalKMeans(s.rows.data(), s.n(), s.dim, o);
    EXPECT_TRUE(samePartition(r.assignment, s.label));
    EXPECT_TRUE(r.converged);
    EXPECT_EQ(r.sampled, s.n());
    ASSERT_EQ(r.centroids.rows(), 6);
    ASSERT_EQ(r.centroids.cols(), 48);
    for (int j = 0; j < 6; ++j) {
        EXPECT_NEAR(r.centroids.row(j).norm(), 1.f, 1e-5f);
        EXPECT_EQ(r.sizes[j], 80);
        // The centroid of the cluster holding planted cluster c lies near e_c.
        Eigen::Index c;
        r.centroids.row(j).maxCoeff(&c);
        EXPECT_GT(r.centroids(j, c), 0.99f);
    }
    for (size_t i = 0; i < s.n(); ++i) {
        const float dot =
            r.centroids.row(r.assignment[i])
                .dot(Eigen::Map<const Eigen::RowVectorXf>(s.rows.data() + i * s.dim, s.dim));
        EXPECT_NEAR(std::cos(r.angles[i]), dot, 1e-5f);
    }
}

TEST(ClusterKMeans, RecoversDiffuseClustersForEverySeed) {
    // Eight diffuse clusters: plain k-means++ draws put two centres in one cluster for some
    // seeds; the farthest-point candidate of the seeding avoids it.
    const auto s = plantedClusters(8, 100, 40, 0.5, 1);
    for (uint64_t seed = 0; seed < 10; ++seed) {
        KMeansOptions o;
        o.k = 8;
        o.seed = seed;
        EXPECT_TRUE(
            samePartition(sphericalKMeans(s.rows.data(), s.n(), s.dim, o).assignment, s.label))
            << "seed " << seed;
    }
}

TEST(ClusterKMeans, RestartsKeepTheLowestObjective) {
    // Uniform directions: many local optima. The first of several runs is the single run.
    const auto s = plantedClusters(1, 1500, 12, 50.0, 6);
    int improved = 0;
    for (uint64_t seed = 0; seed < 8; ++seed) {
        KMeansOptions o;
        o.k = 6;
        o.seed = seed;
        const KMeansResult one = sphericalKMeans(s.rows.data(), s.n(), s.dim, o);
        o.restarts = 4;
        const KMeansResult best = sphericalKMeans(s.rows.data(), s.n(), s.dim, o);
        EXPECT_LE(best.inertia, one.inertia) << seed;
        improved += best.inertia < one.inertia;
        double sum = 0;  // inertia is the objective over the (whole) sample
        for (float a : best.angles) sum += 1.0 - std::cos(static_cast<double>(a));
        EXPECT_NEAR(best.inertia, sum, 1e-3 * sum);
    }
    EXPECT_GT(improved, 0);
}

TEST(ClusterKMeans, SubsampleThenAssignAll) {
    const auto s = plantedClusters(4, 500, 32, 0.4, 11);
    KMeansOptions o;
    o.k = 4;
    o.sampleCap = 150;
    const KMeansResult r = sphericalKMeans(s.rows.data(), s.n(), s.dim, o);
    EXPECT_EQ(r.sampled, 150u);
    EXPECT_EQ(r.assignment.size(), s.n());
    EXPECT_TRUE(samePartition(r.assignment, s.label));
    int total = 0;
    for (int z : r.sizes) total += z;
    EXPECT_EQ(total, static_cast<int>(s.n()));

    o.sampleCap = 0;
    EXPECT_EQ(sphericalKMeans(s.rows.data(), s.n(), s.dim, o).sampled, s.n());
    o.sampleCap = 2;  // below K: K points are sampled
    EXPECT_EQ(sphericalKMeans(s.rows.data(), s.n(), s.dim, o).sampled, 4u);
}

TEST(ClusterKMeans, SampleOnlyAssignmentSkipsThePassOverEveryRow) {
    const auto s = plantedClusters(4, 500, 32, 0.4, 11);
    KMeansOptions o;
    o.k = 4;
    o.sampleCap = 150;
    const KMeansResult all = sphericalKMeans(s.rows.data(), s.n(), s.dim, o);
    o.assignAll = false;
    const KMeansResult sample = sphericalKMeans(s.rows.data(), s.n(), s.dim, o);
    EXPECT_EQ(sample.centroids, all.centroids);  // the same clustering
    EXPECT_EQ(sample.sampled, 150u);
    ASSERT_EQ(sample.assignment.size(), 150u);
    ASSERT_EQ(sample.angles.size(), 150u);
    int total = 0;
    for (int z : sample.sizes) total += z;
    EXPECT_EQ(total, 150);
    for (size_t i = 0; i < 150; ++i) {
        ASSERT_GE(sample.assignment[i], 0);
        ASSERT_LT(sample.assignment[i], 4);
        EXPECT_GT(sample.angles[i], 0.f);
        EXPECT_LT(sample.angles[i], 1.2f);
    }
    // With no subsample the Lloyd loop's last assignment is the result: the same as a full pass.
    o.sampleCap = 0;
    o.assignAll = true;
    const KMeansResult whole = sphericalKMeans(s.rows.data(), s.n(), s.dim, o);
    EXPECT_TRUE(samePartition(whole.assignment, s.label));
    ASSERT_EQ(whole.angles.size(), s.n());
    for (size_t i = 0; i < s.n(); ++i) {
        const auto c = whole.centroids.row(whole.assignment[i]);
        const Eigen::Map<const Eigen::VectorXf> x(s.rows.data() + i * size_t(s.dim), s.dim);
        const double cosine = std::clamp(double(c.dot(x)), -1.0, 1.0);
        EXPECT_NEAR(whole.angles[i], std::acos(cosine), 2e-4) << i;
    }
}

TEST(ClusterKMeans, DeterministicForASeedAndAnyThreadCount) {
    // Uniform random directions: no planted structure, so the result depends on the seed.
    const auto s = plantedClusters(1, 3000, 16, 50.0, 3);
    KMeansOptions o;
    o.k = 8;
    o.sampleCap = 2500;
    o.seed = 42;
    o.threads = 1;
    const KMeansResult a = sphericalKMeans(s.rows.data(), s.n(), s.dim, o);
    o.threads = 2;
    const KMeansResult b = sphericalKMeans(s.rows.data(), s.n(), s.dim, o);
    EXPECT_EQ(a.assignment, b.assignment);
    EXPECT_EQ(a.centroids, b.centroids);
    EXPECT_EQ(a.iterations, b.iterations);
    o.seed = 43;
    const KMeansResult c = sphericalKMeans(s.rows.data(), s.n(), s.dim, o);
    EXPECT_NE(a.assignment, c.assignment);
}

TEST(ClusterKMeans, EmptyClusterIsReseededWithTheFarthestPoint) {
    const auto s = plantedClusters(4, 50, 12, 0.3, 5);
    KMeansOptions o;
    o.k = 4;
    // Three good starts and one pointing away from every point: it gets no point at first.
    o.initialCentroids = Eigen::MatrixXf::Zero(4, 12);
    o.initialCentroids(0, 0) = o.initialCentroids(1, 1) = o.initialCentroids(2, 2) = 1.f;
    o.initialCentroids.row(3).head(4).setConstant(-1.f);
    const KMeansResult r = sphericalKMeans(s.rows.data(), s.n(), s.dim, o);
    EXPECT_TRUE(samePartition(r.assignment, s.label));
    for (int z : r.sizes) EXPECT_EQ(z, 50);
    EXPECT_GT(r.centroids(3, 3), 0.99f);

    o.maxIterations = 1;  // only the re-seeding update happened: cluster 3 holds one point
    const KMeansResult once = sphericalKMeans(s.rows.data(), s.n(), s.dim, o);
    EXPECT_GT(once.sizes[3], 0);
    EXPECT_FALSE(once.converged);
}

TEST(ClusterKMeans, FewerDistinctDirectionsThanClusters) {
    std::vector<float> rows;
    for (int i = 0; i < 20; ++i) {
        rows.insert(rows.end(), {1.f, 0.f, 0.f});
        rows.insert(rows.end(), {0.f, 2.f, 0.f});  // not unit: used as x / |x|
    }
    KMeansOptions o;
    o.k = 3;
    o.maxIterations = 10;
    const KMeansResult r = sphericalKMeans(rows.data(), 40, 3, o);
    int total = 0, nonEmpty = 0;
    for (int z : r.sizes) {
        total += z;
        nonEmpty += z > 0;
    }
    EXPECT_EQ(total, 40);
    EXPECT_EQ(nonEmpty, 2);
    for (float a : r.angles) EXPECT_NEAR(a, 0.f, 1e-6f);
}

TEST(ClusterKMeans, Errors) {
    const auto s = plantedClusters(2, 3, 4, 0.1, 1);
    KMeansOptions o;
    o.k = 2;
    EXPECT_NE(thrownMessage([&] { sphericalKMeans(s.rows.data(), 0, 4, o); }).find("empty"),
              std::string::npos);
    o.k = 0;
    EXPECT_NE(thrownMessage([&] { sphericalKMeans(s.rows.data(), 6, 4, o); }).find("K must"),
              std::string::npos);
    o.k = 7;
    EXPECT_NE(thrownMessage([&] {
                  sphericalKMeans(s.rows.data(), 6, 4, o);
              }).find("larger than the number of points (6)"),
              std::string::npos);
    o.k = 2;
    std::vector<float> bad = s.rows;
    bad[4 * 4 + 0] = bad[4 * 4 + 1] = bad[4 * 4 + 2] = bad[4 * 4 + 3] = 0.f;
    EXPECT_NE(thrownMessage([&] { sphericalKMeans(bad.data(), 6, 4, o); }).find("row 4"),
              std::string::npos);
    bad = s.rows;
    bad[5 * 4 + 2] = std::nanf("");
    EXPECT_NE(thrownMessage([&] { sphericalKMeans(bad.data(), 6, 4, o); }).find("row 5"),
              std::string::npos);
    o.sampleCap = 3;  // the bad row may be outside the subsample: still found when assigning
    EXPECT_NE(thrownMessage([&] { sphericalKMeans(bad.data(), 6, 4, o); }).find("row 5"),
              std::string::npos);
    o.sampleCap = 4096;
    o.initialCentroids = Eigen::MatrixXf::Ones(3, 4);
    EXPECT_NE(thrownMessage([&] { sphericalKMeans(s.rows.data(), 6, 4, o); }).find("K x E"),
              std::string::npos);
    o.initialCentroids = Eigen::MatrixXf();
    o.maxIterations = 0;
    EXPECT_THROW(sphericalKMeans(s.rows.data(), 6, 4, o), std::invalid_argument);
    o.maxIterations = 50;
    o.restarts = 0;
    EXPECT_THROW(sphericalKMeans(s.rows.data(), 6, 4, o), std::invalid_argument);
}

TEST(ClusterKMeans, Float16PathMatchesTheFloatPath) {
    const auto s = plantedClusters(5, 400, 64, 0.5, 9);
    std::vector<uint16_t> halves(s.rows.size());
    floatsToHalves(s.rows.data(), halves.data(), s.rows.size());
    std::vector<float> rounded(s.rows.size());
    halvesToFloats(halves.data(), rounded.data(), rounded.size());

    KMeansOptions o;
    o.k = 5;
    o.sampleCap = 700;  // subsample + blocked assignment of all 2000 rows
    const KMeansResult h = sphericalKMeans(halves.data(), s.n(), s.dim, o);
    const KMeansResult r = sphericalKMeans(rounded.data(), s.n(), s.dim, o);
    // The rounded-float computation (up to float reduction order).
    EXPECT_EQ(h.assignment, r.assignment);
    EXPECT_LT((h.centroids - r.centroids).cwiseAbs().maxCoeff(), 1e-6f);

    const KMeansResult f = sphericalKMeans(s.rows.data(), s.n(), s.dim, o);
    EXPECT_EQ(h.assignment, f.assignment);
    EXPECT_LT((h.centroids - f.centroids).cwiseAbs().maxCoeff(), 1e-3f);
    for (size_t i = 0; i < s.n(); ++i) ASSERT_NEAR(h.angles[i], f.angles[i], 1e-3f);
}
