#include "core/cluster/umap.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#include "core/errors.h"

namespace proreff {
namespace {

using RowMatrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/// n x n distances (cosine: 1 - cos of the normalised rows; else Euclidean).
Eigen::MatrixXf pairwiseDistances(const RowMatrix& x, bool cosine) {
    if (cosine) {
        const RowMatrix u = x.rowwise().normalized();
        return (1.f - (u * u.transpose()).array()).max(0.f).matrix();
    }
    const Eigen::VectorXf sq = x.rowwise().squaredNorm();
    Eigen::MatrixXf d = -2.f * (x * x.transpose());
    d.colwise() += sq;
    d.rowwise() += sq.transpose();
    return d.array().max(0.f).sqrt().matrix();
}

/// The k nearest neighbours of each row (itself excluded), nearest first.
std::vector<std::vector<int>> nearest(const Eigen::MatrixXf& d, int k) {
    const int n = int(d.rows());
    std::vector<std::vector<int>> out(static_cast<size_t>(n));
    std::vector<int> idx(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i) {
        std::iota(idx.begin(), idx.end(), 0);
        std::swap(idx[size_t(i)], idx.back());
        const auto less = [&](int a, int b) {
            return d(i, a) < d(i, b) || (d(i, a) == d(i, b) && a < b);
        };
        std::partial_sort(idx.begin(), idx.begin() + k, idx.end() - 1, less);
        out[size_t(i)].assign(idx.begin(), idx.begin() + k);
    }
    return out;
}

struct Edge {
    int a, b;
    float weight;
};

/// The symmetrised fuzzy simplicial set as an edge list (a < b).
std::vector<Edge> fuzzyGraph(const Eigen::MatrixXf& d, const std::vector<std::vector<int>>& knn,
                             int k) {
    const int n = int(d.rows());
    const double target = std::log2(double(k));
    std::vector<std::vector<std::pair<int, float>>> w(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i) {
        const auto& nb = knn[size_t(i)];
        float rho = 0;
        for (int j : nb)
            if (d(i, j) > 0) {
                rho = d(i, j);
                break;
            }
        double lo = 0, hi = 1e30, sigma = 1;
        for (int it = 0; it < 64; ++it) {
            double sum = 0;
            for (int j : nb) sum += std::exp(-std::max(0.0, double(d(i, j)) - rho) / sigma);
            if (std::abs(sum - target) < 1e-5) break;
            if (sum > target) {
                hi = sigma;
                sigma = (lo + hi) / 2;
            } else {
                lo = sigma;
                sigma = hi >= 1e30 ? sigma * 2 : (lo + hi) / 2;
            }
        }
        for (int j : nb)
            w[size_t(i)].emplace_back(
                j, float(std::exp(-std::max(0.0, double(d(i, j)) - rho) / sigma)));
    }
    // Fuzzy union: w_ij + w_ji - w_ij w_ji.
    std::vector<Edge> edges;
    const auto weightOf = [&](int i, int j) {
        for (const auto& [m, v] : w[size_t(i)])
            if (m == j) return v;
        return 0.f;
    };
    for (int i = 0; i < n; ++i)
        for (const auto& [j, wij] : w[size_t(i)]) {
            const float wji = weightOf(j, i);
            if (wji > 0 && j < i) continue;  // counted from j's side
            const float u = wij + wji - wij * wji;
            if (u > 0) edges.push_back({std::min(i, j), std::max(i, j), u});
        }
    return edges;
}

/// The first two principal components of the rows, scaled to [-10, 10].
Eigen::MatrixX2f pcaInit(const RowMatrix& x) {
    const RowMatrix c = x.rowwise() - x.colwise().mean();
    Eigen::MatrixX2f y(x.rows(), 2);
    if (x.cols() >= 2) {
        const Eigen::MatrixXf cov =
            (c.transpose() * c) / float(std::max<Eigen::Index>(1, x.rows() - 1));
        Eigen::SelfAdjointEigenSolver<Eigen::MatrixXf> es(cov);
        const Eigen::Index m = cov.rows();
        y.col(0) = c * es.eigenvectors().col(m - 1);
        y.col(1) = c * es.eigenvectors().col(m - 2);
    } else {
        y.col(0) = c.col(0);
        y.col(1).setZero();
    }
    const float scale = y.cwiseAbs().maxCoeff();
    if (scale > 0) y *= 10.f / scale;
    return y;
}

float clip(float g) {
    return std::clamp(g, -4.f, 4.f);
}

}  // namespace

Eigen::Vector2f umapCurve(float minDist) {
    // Least squares over a grid, then a finer grid around the best point.
    std::vector<double> xs, ys;
    for (int i = 1; i <= 300; ++i) {
        const double x = 3.0 * i / 300;
        xs.push_back(x);
        ys.push_back(x <= minDist ? 1.0 : std::exp(-(x - minDist)));
    }
    const auto err = [&](double a, double b) {
        double e = 0;
        for (size_t i = 0; i < xs.size(); ++i) {
            const double r = 1.0 / (1.0 + a * std::pow(xs[i], 2 * b)) - ys[i];
            e += r * r;
        }
        return e;
    };
    double ba = 1, bb = 1, best = err(1, 1);
    double stepA = 0.25, stepB = 0.1;
    for (int round = 0; round < 6; ++round) {
        const double ca = ba, cb = bb;
        for (int i = -10; i <= 10; ++i)
            for (int j = -10; j <= 10; ++j) {
                const double a = ca + i * stepA, b = cb + j * stepB;
                if (a <= 0 || b <= 0) continue;
                const double e = err(a, b);
                if (e < best) best = e, ba = a, bb = b;
            }
        stepA /= 5;
        stepB /= 5;
    }
    return {float(ba), float(bb)};
}

Eigen::MatrixX2f umapLayout(const float* rows, size_t n, int dim, const UmapOptions& o) {
    if (n < 3) throw UsageError("UMAP needs at least 3 points, got " + std::to_string(n));
    if (dim < 1) throw UsageError("UMAP: dimension must be >= 1");
    if (o.neighbors < 2 || size_t(o.neighbors) >= n)
        throw UsageError("UMAP: neighbors must be in [2, n), got " + std::to_string(o.neighbors));
    if (o.epochs < 1) throw UsageError("UMAP: epochs must be >= 1");
    const RowMatrix x = Eigen::Map<const RowMatrix>(rows, Eigen::Index(n), dim);
    for (Eigen::Index i = 0; i < x.rows(); ++i)
        if (!x.row(i).allFinite() || (o.cosine && x.row(i).norm() == 0))
            throw UsageError("UMAP: row " + std::to_string(i) + " is not finite" +
                             (o.cosine ? " or is zero" : ""));
    const Eigen::MatrixXf d = pairwiseDistances(x, o.cosine);
    const std::vector<Edge> edges = fuzzyGraph(d, nearest(d, o.neighbors), o.neighbors);
    Eigen::MatrixX2f y = pcaInit(x);
    std::mt19937_64 rng(o.seed * 0x9e3779b97f4a7c15ULL + 7);
    std::normal_distribution<float> jitter(0.f, 1e-4f);
    for (Eigen::Index i = 0; i < y.rows(); ++i) y(i, 0) += jitter(rng), y(i, 1) += jitter(rng);
    if (edges.empty()) return y;

    const Eigen::Vector2f ab = umapCurve(o.minDist);
    const float a = ab(0), b = ab(1);
    float maxW = 0;
    for (const Edge& e : edges) maxW = std::max(maxW, e.weight);
    std::vector<float> every(edges.size()), next(edges.size());
    for (size_t k = 0; k < edges.size(); ++k) every[k] = next[k] = maxW / edges[k].weight;
    std::uniform_int_distribution<int> pick(0, int(n) - 1);
    for (int epoch = 1; epoch <= o.epochs; ++epoch) {
        const float alpha = o.learningRate * (1.f - float(epoch - 1) / float(o.epochs));
        for (size_t k = 0; k < edges.size(); ++k) {
            if (next[k] > float(epoch)) continue;
            next[k] += every[k];
            const int i = edges[k].a, j = edges[k].b;
            Eigen::Vector2f diff = (y.row(i) - y.row(j)).transpose();
            float d2 = diff.squaredNorm();
            if (d2 > 0) {
                const float c = -2.f * a * b * std::pow(d2, b - 1.f) / (1.f + a * std::pow(d2, b));
                for (int t = 0; t < 2; ++t) {
                    const float g = clip(c * diff(t)) * alpha;
                    y(i, t) += g;
                    y(j, t) -= g;
                }
            }
            for (int s = 0; s < o.negativeSamples; ++s) {
                const int m = pick(rng);
                if (m == i) continue;
                diff = (y.row(i) - y.row(m)).transpose();
                d2 = diff.squaredNorm();
                const float c = 2.f * b / ((0.001f + d2) * (1.f + a * std::pow(d2, b)));
                for (int t = 0; t < 2; ++t) y(i, t) += (d2 > 0 ? clip(c * diff(t)) : 4.f) * alpha;
            }
        }
    }
    return y;
}

double neighbourhoodPreservation(const float* rows, size_t n, int dim,
                                 const Eigen::MatrixX2f& layout, int k, bool cosine) {
    if (layout.rows() != Eigen::Index(n))
        throw UsageError("neighbourhoodPreservation: the layout has another number of points");
    if (k < 1 || size_t(k) >= n) throw UsageError("neighbourhoodPreservation: k must be in [1, n)");
    const RowMatrix x = Eigen::Map<const RowMatrix>(rows, Eigen::Index(n), dim);
    const RowMatrix l = layout;
    const auto in = nearest(pairwiseDistances(x, cosine), k);
    const auto out = nearest(pairwiseDistances(l, false), k);
    double kept = 0;
    for (size_t i = 0; i < n; ++i) {
        std::vector<int> a = in[i], b = out[i];
        std::sort(a.begin(), a.end());
        std::sort(b.begin(), b.end());
        std::vector<int> both;
        std::set_intersection(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(both));
        kept += double(both.size()) / k;
    }
    return kept / double(n);
}

}  // namespace proreff
