// The clustering kernel's row-by-centroid dot products (blocked for K <= 16, Eigen beyond) and
// the assignment built on them, against plain double-precision sums.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/cluster/cluster_kernel.h"
#include "core/util/rng.h"

using namespace proreff;

namespace {

std::vector<float> randomRows(size_t n, int dim, uint64_t seed) {
    Rng rng(seed);
    std::vector<float> v(n * size_t(dim));
    for (float& x : v) x = static_cast<float>(rng.normal(0, 1));
    return v;
}

double dot(const float* a, const float* b, int dim) {
    double s = 0;
    for (int e = 0; e < dim; ++e) s += double(a[e]) * b[e];
    return s;
}

}  // namespace

TEST(ClusterKernel, DotsMatchPlainSumsForEveryBlockShape) {
    for (int k : {1, 3, 10, 16, 17, 24})
        for (int dim : {5, 8, 13, 768})
            for (size_t n : {size_t(1), size_t(2), size_t(7)}) {
                const auto rows = randomRows(n, dim, 1 + k * 1000 + dim);
                const auto vecs = randomRows(size_t(k), dim, 2 + k);
                std::vector<float> out(n * size_t(k), NAN);
                cluster_kernel::dotsWithRows(rows.data(), n, dim, vecs.data(), k, out.data());
                for (size_t i = 0; i < n; ++i)
                    for (int j = 0; j < k; ++j) {
                        const double want = dot(rows.data() + i * dim, vecs.data() + j * dim, dim);
                        EXPECT_NEAR(out[i * k + j], want, 1e-4 * std::sqrt(double(dim)))
                            << "k " << k << " dim " << dim << " row " << i << " vec " << j;
                    }
            }
}

TEST(ClusterKernel, AssignRowsPicksTheLargestDotAndItsAngle) {
    const int dim = 40, k = 10;
    const size_t n = 33;
    auto centroids = randomRows(size_t(k), dim, 5);
    cluster_kernel::normalizeRows(centroids.data(), size_t(k), dim);
    const auto rows = randomRows(n, dim, 6);
    std::vector<int> best(n);
    std::vector<float> cosine(n), angle(n), sums(size_t(k) * dim, 0.f);
    cluster_kernel::assignRows(rows.data(), n, dim, centroids.data(), k, best.data(), cosine.data(),
                               angle.data(), sums.data());
    std::vector<double> want(size_t(k) * dim, 0.0);
    for (size_t i = 0; i < n; ++i) {
        const float* x = rows.data() + i * dim;
        int arg = 0;
        for (int j = 1; j < k; ++j)
            if (dot(x, centroids.data() + j * dim, dim) > dot(x, centroids.data() + arg * dim, dim))
                arg = j;
        EXPECT_EQ(best[i], arg) << i;
        const double norm = std::sqrt(dot(x, x, dim));
        const double c = dot(x, centroids.data() + arg * dim, dim) / norm;
        EXPECT_NEAR(cosine[i], c, 1e-5);
        EXPECT_NEAR(angle[i], std::acos(c), 1e-4);
        for (int e = 0; e < dim; ++e) want[size_t(arg) * dim + e] += x[e] / norm;
    }
    for (size_t i = 0; i < want.size(); ++i) EXPECT_NEAR(sums[i], want[i], 1e-4);
}
