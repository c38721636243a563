// UMAP (core/cluster/umap.h) on separable synthetic clusters: the layout keeps the clusters
// apart and the neighbourhoods, is seeded, fits the known curve, and refuses bad input.
#include <gtest/gtest.h>

#include <random>

#include "core/cluster/umap.h"
#include "core/errors.h"

using namespace proreff;

namespace {

using RowMatrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/// `clusters` Gaussian blobs of `per` points each around random unit centres in R^dim.
RowMatrix blobs(int clusters, int per, int dim, float noise, std::vector<int>& label) {
    std::mt19937 rng(11);
    std::normal_distribution<float> g(0.f, 1.f);
    RowMatrix x(clusters * per, dim);
    label.clear();
    for (int c = 0; c < clusters; ++c) {
        Eigen::VectorXf centre(dim);
        for (int e = 0; e < dim; ++e) centre(e) = g(rng);
        centre.normalize();
        for (int i = 0; i < per; ++i) {
            for (int e = 0; e < dim; ++e) x(c * per + i, e) = centre(e) + noise * g(rng);
            label.push_back(c);
        }
    }
    return x;
}

}  // namespace

TEST(Umap, CurveMatchesTheReferenceFitForMinDistTenth) {
    const Eigen::Vector2f ab = umapCurve(0.1f);
    EXPECT_NEAR(ab(0), 1.577, 0.05);
    EXPECT_NEAR(ab(1), 0.895, 0.03);
}

TEST(Umap, SeparableClustersStaySeparateAndNeighbourhoodsAreKept) {
    std::vector<int> label;
    const RowMatrix x = blobs(4, 60, 32, 0.04f, label);
    UmapOptions o;
    o.seed = 3;
    const Eigen::MatrixX2f y = umapLayout(x.data(), size_t(x.rows()), int(x.cols()), o);
    ASSERT_EQ(y.rows(), x.rows());
    ASSERT_TRUE(y.allFinite());
    // 1-nearest-neighbour labels in the layout.
    int right = 0;
    for (Eigen::Index i = 0; i < y.rows(); ++i) {
        Eigen::Index best = -1;
        float bestD = 1e30f;
        for (Eigen::Index j = 0; j < y.rows(); ++j) {
            if (j == i) continue;
            const float d = (y.row(i) - y.row(j)).squaredNorm();
            if (d < bestD) bestD = d, best = j;
        }
        right += label[size_t(i)] == label[size_t(best)];
    }
    EXPECT_GE(double(right) / double(y.rows()), 0.99);
    // Cluster spreads are small against the distances between cluster centres.
    std::vector<Eigen::Vector2f> centre(4, Eigen::Vector2f::Zero());
    for (Eigen::Index i = 0; i < y.rows(); ++i)
        centre[size_t(label[size_t(i)])] += y.row(i).transpose() / 60.f;
    double spread = 0, between = 1e30;
    for (Eigen::Index i = 0; i < y.rows(); ++i)
        spread +=
            (y.row(i).transpose() - centre[size_t(label[size_t(i)])]).norm() / double(y.rows());
    for (int a = 0; a < 4; ++a)
        for (int b = a + 1; b < 4; ++b)
            between = std::min(between, double((centre[a] - centre[b]).norm()));
    EXPECT_LT(spread * 3, between);
    // Each point keeps a good share of its input neighbours (chance: 10 / 239), about twice what
    // the PCA initialisation alone keeps (one SGD epoch barely moves it).
    const double kept = neighbourhoodPreservation(x.data(), size_t(x.rows()), int(x.cols()), y, 10);
    EXPECT_GT(kept, 0.3);
    UmapOptions init = o;
    init.epochs = 1;
    const Eigen::MatrixX2f y0 = umapLayout(x.data(), size_t(x.rows()), int(x.cols()), init);
    EXPECT_GT(kept,
              1.5 * neighbourhoodPreservation(x.data(), size_t(x.rows()), int(x.cols()), y0, 10));

    const Eigen::MatrixX2f again = umapLayout(x.data(), size_t(x.rows()), int(x.cols()), o);
    EXPECT_EQ(again, y);  // seeded
    o.seed = 4;
    EXPECT_NE(umapLayout(x.data(), size_t(x.rows()), int(x.cols()), o), y);
}

TEST(Umap, BadInputIsRefused) {
    std::vector<int> label;
    RowMatrix x = blobs(2, 5, 4, 0.1f, label);
    UmapOptions o;
    o.neighbors = 10;  // >= n
    EXPECT_THROW(umapLayout(x.data(), 10, 4, o), UsageError);
    o.neighbors = 3;
    EXPECT_THROW(umapLayout(x.data(), 2, 4, o), UsageError);
    x(3, 1) = std::nanf("");
    EXPECT_THROW(umapLayout(x.data(), 10, 4, o), UsageError);
    x.row(3).setZero();
    EXPECT_THROW(umapLayout(x.data(), 10, 4, o), UsageError);  // cosine of a zero row
    o.cosine = false;
    EXPECT_NO_THROW(umapLayout(x.data(), 10, 4, o));
}
