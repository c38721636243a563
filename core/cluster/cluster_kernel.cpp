// Built with -O3 -march=native (see core/CMakeLists.txt). Eigen is renamed here so its
// wide-vector instantiations and aligned allocator never meet the rest of the project's Eigen.
#define Eigen proreff_cluster_eigen
#define EIGEN_DONT_PARALLELIZE
#include "core/cluster/cluster_kernel.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>

namespace proreff::cluster_kernel {
namespace {

using RowMat = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using ConstRows = Eigen::Map<const RowMat>;
using Rows = Eigen::Map<RowMat>;

}  // namespace

size_t normalizeRows(float* rows, size_t n, int dim) {
    size_t firstBad = n;
    Rows m(rows, static_cast<Eigen::Index>(n), dim);
    for (size_t i = 0; i < n; ++i) {
        const float norm = m.row(static_cast<Eigen::Index>(i)).norm();
        if (!(norm > 0.f) || !std::isfinite(norm)) {
            if (firstBad == n) firstBad = i;
            continue;
        }
        m.row(static_cast<Eigen::Index>(i)) *= 1.f / norm;
    }
    return firstBad;
}

void dotsWithRows(const float* rows, size_t n, int dim, const float* vecs, int count, float* out) {
    const auto rowsN = static_cast<Eigen::Index>(n);
    Rows(out, rowsN, count).noalias() =
        ConstRows(rows, rowsN, dim) * ConstRows(vecs, count, dim).transpose();
}

float unitAngle(const float* a, const float* b, int dim) {
    using Vec = Eigen::Map<const Eigen::VectorXf>;
    const float chord = (Vec(a, dim) - Vec(b, dim)).norm();
    return 2.f * std::asin(std::min(1.f, 0.5f * chord));
}

void assignRows(const float* rows, size_t n, int dim, const float* centroids, int k, int* best,
                float* cosine, float* angle, float* sums) {
    const auto rowsN = static_cast<Eigen::Index>(n);
    const ConstRows x(rows, rowsN, dim);
    const ConstRows c(centroids, k, dim);
    RowMat dots(rowsN, k);
    dots.noalias() = x * c.transpose();
    constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
    for (Eigen::Index i = 0; i < rowsN; ++i) {
        int arg = 0;
        float top = dots(i, 0);
        for (int j = 1; j < k; ++j) {
            if (dots(i, j) > top) {
                top = dots(i, j);
                arg = j;
            }
        }
        best[i] = arg;
        const float norm = x.row(i).norm();
        if (!(norm > 0.f) || !std::isfinite(norm)) {
            if (cosine) cosine[i] = kNaN;
            if (angle) angle[i] = kNaN;
            continue;
        }
        const float inv = 1.f / norm;
        if (cosine) cosine[i] = top * inv;
        if (angle) {
            const float chord = (x.row(i) * inv - c.row(arg)).norm();
            angle[i] = 2.f * std::asin(std::min(1.f, 0.5f * chord));
        }
        if (sums) Rows(sums, k, dim).row(arg) += x.row(i) * inv;
    }
}

}  // namespace proreff::cluster_kernel
