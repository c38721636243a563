// The angular standard deviation per cluster.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "core/cluster/angular_stats.h"
#include "core/cluster/cluster_summary.h"

using namespace proreff;

namespace {

/// Points at angle alpha from e_0 in dim dimensions: cos(alpha) e_0 +- sin(alpha) e_j, j >= 1.
std::vector<float> ringAround(double alpha, int dim, int count) {
    std::vector<float> rows;
    for (int i = 0; i < count; ++i) {
        std::vector<float> x(static_cast<size_t>(dim), 0.f);
        x[0] = static_cast<float>(std::cos(alpha));
        x[1 + (i / 2) % (dim - 1)] = static_cast<float>((i % 2 ? -1 : 1) * std::sin(alpha));
        rows.insert(rows.end(), x.begin(), x.end());
    }
    return rows;
}

}  // namespace

TEST(ClusterStats, IdenticalPointsHaveZeroSigma) {
    std::vector<float> rows;
    for (int i = 0; i < 50; ++i) rows.insert(rows.end(), {0.3f, -0.5f, 0.1f, 0.8f, 0.05f});
    KMeansOptions o;
    o.k = 1;
    const ClusterSummary s = summarize(rows.data(), 50, 5, o);
    ASSERT_EQ(s.sigma.size(), 1);
    EXPECT_LT(s.sigma(0), 1e-6f);  // arccos of a float dot product would give ~3e-4 here
    EXPECT_EQ(s.sizes[0], 50);
    const Eigen::VectorXf direct =
        angularSigma(rows.data(), 50, 5, s.centroids, std::vector<int>(50, 0));
    EXPECT_LT(direct(0), 1e-6f);
}

TEST(ClusterStats, PointsAtAKnownAngleHaveThatSigma) {
    for (double alpha : {1e-3, 0.05, 0.3, 1.0, 2.0}) {
        const std::vector<float> rows = ringAround(alpha, 9, 32);
        KMeansOptions o;
        o.k = 1;
        const ClusterSummary s = summarize(rows.data(), 32, 9, o);
        // The normalised mean is e_0 below 90 degrees and -e_0 beyond (angle pi - alpha).
        const double expected = alpha < M_PI / 2 ? alpha : M_PI - alpha;
        EXPECT_NEAR(std::abs(s.centroids(0, 0)), 1.f, 1e-6f) << alpha;
        EXPECT_NEAR(s.sigma(0), expected, 2e-6 + 1e-6 * alpha) << alpha;
        Eigen::MatrixXf c = Eigen::MatrixXf::Zero(1, 9);
        c(0, 0) = 3.f;  // normalised by angularSigma
        EXPECT_NEAR(angularSigma(rows.data(), 32, 9, c, std::vector<int>(32, 0))(0), alpha,
                    2e-6 + 1e-6 * alpha);
    }
}

TEST(ClusterStats, SigmaIsTheRootMeanSquareAngle) {
    std::vector<float> rows = ringAround(0.2, 6, 10);
    const std::vector<float> wide = ringAround(0.6, 6, 30);
    rows.insert(rows.end(), wide.begin(), wide.end());
    Eigen::MatrixXf c = Eigen::MatrixXf::Zero(2, 6);
    c(0, 0) = 1.f;
    c(1, 1) = 1.f;  // an empty second cluster
    const Eigen::VectorXf sigma = angularSigma(rows.data(), 40, 6, c, std::vector<int>(40, 0));
    EXPECT_NEAR(sigma(0), std::sqrt((10 * 0.04 + 30 * 0.36) / 40), 1e-6);
    EXPECT_EQ(sigma(1), 0.f);
}

TEST(ClusterStats, FromAnglesAndErrors) {
    const Eigen::VectorXf s = angularSigmaFromAngles({0.1f, 0.3f, 0.5f}, {1, 0, 1}, 3);
    EXPECT_NEAR(s(0), 0.3f, 1e-7f);
    EXPECT_NEAR(s(1), std::sqrt((0.01f + 0.25f) / 2), 1e-7f);
    EXPECT_EQ(s(2), 0.f);
    EXPECT_THROW(angularSigmaFromAngles({0.1f}, {0, 1}, 2), std::invalid_argument);
    EXPECT_THROW(angularSigmaFromAngles({0.1f}, {2}, 2), std::invalid_argument);
    const std::vector<float> rows = ringAround(0.1, 4, 4);
    EXPECT_THROW(angularSigma(rows.data(), 4, 4, Eigen::MatrixXf::Ones(1, 3), {0, 0, 0, 0}),
                 std::invalid_argument);
    EXPECT_THROW(angularSigma(rows.data(), 4, 4, Eigen::MatrixXf::Zero(1, 4), {0, 0, 0, 0}),
                 std::invalid_argument);
}
