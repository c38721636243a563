// The clustering kernel's body, compiled once per instruction set by cluster_kernel_avx2.cpp and
// cluster_kernel_avx512.cpp (flags in core/CMakeLists.txt) into namespace PROREFF_KERNEL_NS;
// cluster_kernel.cpp dispatches (core/util/cpu_features.h). The including file renames Eigen so
// each build's wide-vector instantiations and aligned allocator stay its own.
#ifndef PROREFF_KERNEL_NS
#error "include from cluster_kernel_avx2.cpp or cluster_kernel_avx512.cpp"
#endif
#define EIGEN_DONT_PARALLELIZE
#include <cstddef>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

namespace proreff::cluster_kernel::PROREFF_KERNEL_NS {
namespace {

using RowMat = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using ConstRows = Eigen::Map<const RowMat>;
using Rows = Eigen::Map<RowMat>;

constexpr float kChordAbove = 0.99f;  // cos(0.1415): below this angle, use the chord

// Dots of rows with a few centroids, register-blocked: two rows against all K centroids per pass
// over the row, 2 K accumulators of 8 lanes, so each centroid chunk loaded serves two rows and
// each row chunk K centroids (Eigen's matrix-vector product reloads the row for every centroid
// block). Measured 2-3x faster than it for K = 10, E = 768.
using Lanes = float __attribute__((vector_size(32)));
constexpr int kLanes = 8;
constexpr int kMaxBlockedK = 16;

inline Lanes loadLanes(const float* p) {
    Lanes v;
    __builtin_memcpy(&v, p, sizeof(v));
    return v;
}

inline float laneSum(Lanes v) {
    return ((v[0] + v[4]) + (v[1] + v[5])) + ((v[2] + v[6]) + (v[3] + v[7]));
}

template <int R, int K>
void dotsBlock(const float* rows, int dim, const float* c, float* out) {
    Lanes acc[R][K] = {};
    const int whole = dim - dim % kLanes;
    for (int e = 0; e < whole; e += kLanes) {
        Lanes x[R];
#pragma GCC unroll 2
        for (int r = 0; r < R; ++r) x[r] = loadLanes(rows + size_t(r) * size_t(dim) + e);
#pragma GCC unroll 16
        for (int j = 0; j < K; ++j) {
            const Lanes cj = loadLanes(c + size_t(j) * size_t(dim) + e);
#pragma GCC unroll 2
            for (int r = 0; r < R; ++r) acc[r][j] += x[r] * cj;
        }
    }
    for (int r = 0; r < R; ++r)
        for (int j = 0; j < K; ++j) {
            float sum = laneSum(acc[r][j]);
            for (int e = whole; e < dim; ++e)
                sum += rows[size_t(r) * size_t(dim) + e] * c[size_t(j) * size_t(dim) + e];
            out[size_t(r) * K + j] = sum;
        }
}

template <int K>
void dotsBlocked(const float* rows, size_t n, int dim, const float* c, float* out) {
    size_t i = 0;
    for (; i + 2 <= n; i += 2) dotsBlock<2, K>(rows + i * size_t(dim), dim, c, out + i * K);
    if (i < n) dotsBlock<1, K>(rows + i * size_t(dim), dim, c, out + i * K);
}

template <int... Ks>
bool dispatchBlocked(std::integer_sequence<int, Ks...>, int k, const float* rows, size_t n, int dim,
                     const float* c, float* out) {
    return ((k == Ks + 1 ? (dotsBlocked<Ks + 1>(rows, n, dim, c, out), true) : false) || ...);
}

/// out (n x k, row-major) = rows . centroids^T. Blocked kernel for k <= 16, Eigen beyond.
void rowDots(const float* rows, size_t n, int dim, const float* centroids, int k, float* out) {
    if (k <= kMaxBlockedK && dispatchBlocked(std::make_integer_sequence<int, kMaxBlockedK>{}, k,
                                             rows, n, dim, centroids, out))
        return;
    const ConstRows c(centroids, k, dim);
    for (size_t i = 0; i < n; ++i) {
        const Eigen::Map<const Eigen::VectorXf> x(rows + i * static_cast<size_t>(dim), dim);
        Eigen::Map<Eigen::VectorXf>(out + i * static_cast<size_t>(k), k).noalias() = c * x;
    }
}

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
    rowDots(rows, n, dim, vecs, count, out);
}

float unitAngle(const float* a, const float* b, int dim) {
    using Vec = Eigen::Map<const Eigen::VectorXf>;
    const float chord = (Vec(a, dim) - Vec(b, dim)).norm();
    return 2.f * std::asin(std::min(1.f, 0.5f * chord));
}

void assignRows(const float* rows, size_t n, int dim, const float* centroids, int k, int* best,
                float* cosine, float* angle, float* sums) {
    const ConstRows c(centroids, k, dim);
    std::vector<float> dots(n * static_cast<size_t>(k));
    rowDots(rows, n, dim, centroids, k, dots.data());
    constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
    for (size_t i = 0; i < n; ++i) {
        const Eigen::Map<const Eigen::VectorXf> x(rows + i * static_cast<size_t>(dim), dim);
        const float* d = dots.data() + i * static_cast<size_t>(k);
        int arg = 0;
        float top = d[0];
        for (int j = 1; j < k; ++j) {
            if (d[j] > top) {
                top = d[j];
                arg = j;
            }
        }
        best[i] = arg;
        if (!cosine && !angle && !sums) continue;
        const float norm = x.norm();
        if (!(norm > 0.f) || !std::isfinite(norm)) {
            if (cosine) cosine[i] = kNaN;
            if (angle) angle[i] = kNaN;
            continue;
        }
        const float inv = 1.f / norm;
        if (cosine) cosine[i] = top * inv;
        if (angle) {
            // arccos loses precision only near 0 (the error is ~1e-7 / sin(theta)): there the
            // angle comes from the chord instead.
            const float cos = top * inv;
            if (cos > kChordAbove) {
                const float chord = (x * inv - c.row(arg).transpose()).norm();
                angle[i] = 2.f * std::asin(std::min(1.f, 0.5f * chord));
            } else {
                angle[i] = std::acos(std::max(-1.f, cos));
            }
        }
        if (sums) Rows(sums, k, dim).row(arg) += x.transpose() * inv;
    }
}

}  // namespace proreff::cluster_kernel::PROREFF_KERNEL_NS
