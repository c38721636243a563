// The angular Wasserstein distance between clusterings.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <stdexcept>

#include "core/cluster/angular_wasserstein.h"
#include "core/io/float16.h"
#include "tests/core/cluster_test_util.h"

using namespace proreff;
using proreff::test::plantedClusters;
using proreff::test::rotatePairs;

namespace {

ClusterSummary handMade(const std::vector<std::vector<float>>& centroids,
                        const std::vector<float>& sigma) {
    ClusterSummary s;
    s.centroids.resize(static_cast<Eigen::Index>(centroids.size()),
                       static_cast<Eigen::Index>(centroids[0].size()));
    for (size_t i = 0; i < centroids.size(); ++i)
        for (size_t e = 0; e < centroids[i].size(); ++e)
            s.centroids(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(e)) =
                centroids[i][e];
    s.sigma =
        Eigen::Map<const Eigen::VectorXf>(sigma.data(), static_cast<Eigen::Index>(sigma.size()));
    s.sizes.assign(centroids.size(), 1);
    return s;
}

KMeansOptions kOptions(int k) {
    KMeansOptions o;
    o.k = k;
    return o;
}

}  // namespace

TEST(ClusterWasserstein, HandMadeSummariesFollowTheFormula) {
    const float c = std::cos(0.3f), s = std::sin(0.3f);
    const ClusterSummary a = handMade({{1, 0, 0}, {0, 1, 0}}, {0.1f, 0.2f});
    // B lists its clusters in the other order: the matching must pair e1 with e1.
    const ClusterSummary b = handMade({{0, 1, 0}, {c, 0, s}}, {0.25f, 0.1f});
    const WassersteinMatch m = angularWassersteinMatch(a, b);
    EXPECT_EQ(m.aToB, (std::vector<int>{1, 0}));
    EXPECT_NEAR(m.distance, ((0.3 + 0.0) + (0.0 + 0.05)) / 2, 1e-6);
    EXPECT_NEAR(angularWasserstein(b, a), m.distance, 1e-12);

    ClusterSummary heavier = b;  // sizes do not weigh in
    heavier.sizes = {1000, 1};
    EXPECT_EQ(angularWasserstein(a, heavier), m.distance);
}

TEST(ClusterWasserstein, DifferentKMatchesTheSmallerCount) {
    const ClusterSummary a = handMade({{1, 0, 0}, {0, 1, 0}}, {0.1f, 0.2f});
    const ClusterSummary b =
        handMade({{0, 0, 1}, {0, 1, 0}, {-1, 0, 0}, {1, 0, 0}}, {0.5f, 0.2f, 0.5f, 0.1f});
    const WassersteinMatch m = angularWassersteinMatch(a, b);
    EXPECT_EQ(m.aToB, (std::vector<int>{3, 1}));
    EXPECT_NEAR(m.distance, 0.0, 1e-7);
    const WassersteinMatch back = angularWassersteinMatch(b, a);
    EXPECT_EQ(back.aToB, (std::vector<int>{-1, 1, -1, 0}));
    EXPECT_NEAR(back.distance, 0.0, 1e-7);
}

TEST(ClusterWasserstein, ZeroForItselfAndSymmetric) {
    const auto x = plantedClusters(8, 100, 40, 0.5, 1);
    const auto y = plantedClusters(8, 120, 40, 0.8, 2);
    KMeansOptions o = kOptions(8);
    o.restarts = 5;  // one greedy k-means++ seeding merges two of these 8 clusters at times
    const ClusterSummary a = summarize(x.rows.data(), x.n(), x.dim, o);
    const ClusterSummary b = summarize(y.rows.data(), y.n(), y.dim, o);
    EXPECT_EQ(angularWasserstein(a, a), 0.0);
    const double ab = angularWasserstein(a, b);
    EXPECT_GT(ab, 0.0);
    EXPECT_NEAR(ab, angularWasserstein(b, a), 1e-12);
    // The same set clustered with another seed: the same clusters, D ~ 0.
    KMeansOptions other = o;
    other.seed = 99;
    const ClusterSummary a2 = summarize(x.rows.data(), x.n(), x.dim, other);
    EXPECT_LT(angularWasserstein(a, a2), 1e-5);
}

TEST(ClusterWasserstein, GrowsAsOneSetIsRotatedAway) {
    const auto x = plantedClusters(6, 150, 32, 0.4, 4);
    const ClusterSummary a = summarize(x.rows.data(), x.n(), x.dim, kOptions(6));
    double previous = 0.0;
    for (double theta : {0.02, 0.05, 0.1, 0.2, 0.4, 0.6}) {
        const std::vector<float> rotated = rotatePairs(x.rows, x.dim, theta);
        const ClusterSummary b = summarize(rotated.data(), x.n(), x.dim, kOptions(6));
        const double d = angularWasserstein(a, b);
        // Rotation moves each centroid by theta and keeps every sigma: D = theta.
        EXPECT_NEAR(d, theta, 1e-4) << theta;
        EXPECT_GT(d, previous);
        previous = d;
    }
}

TEST(ClusterWasserstein, Float16SummaryMatchesFloat) {
    const auto x = plantedClusters(10, 300, 96, 0.7, 8);
    const auto y = plantedClusters(10, 300, 96, 0.9, 9);
    std::vector<uint16_t> hx(x.rows.size()), hy(y.rows.size());
    floatsToHalves(x.rows.data(), hx.data(), hx.size());
    floatsToHalves(y.rows.data(), hy.data(), hy.size());
    const KMeansOptions o = kOptions(10);
    const ClusterSummary fa = summarize(x.rows.data(), x.n(), x.dim, o);
    const ClusterSummary fb = summarize(y.rows.data(), y.n(), y.dim, o);
    const ClusterSummary ha = summarize(hx.data(), x.n(), x.dim, o);
    const ClusterSummary hb = summarize(hy.data(), y.n(), y.dim, o);
    EXPECT_LT((fa.sigma - ha.sigma).cwiseAbs().maxCoeff(), 1e-3f);
    EXPECT_EQ(fa.sizes, ha.sizes);
    EXPECT_NEAR(angularWasserstein(fa, fb), angularWasserstein(ha, hb), 1e-3);
}

TEST(ClusterWasserstein, Errors) {
    const ClusterSummary a = handMade({{1, 0, 0}}, {0.1f});
    const ClusterSummary wide = handMade({{1, 0, 0, 0}}, {0.1f});
    EXPECT_THROW(angularWasserstein(a, wide), std::invalid_argument);
    EXPECT_THROW(angularWasserstein(a, ClusterSummary{}), std::invalid_argument);
    ClusterSummary badSigma = a;
    badSigma.sigma = Eigen::VectorXf::Zero(2);
    EXPECT_THROW(angularWasserstein(badSigma, a), std::invalid_argument);
}
