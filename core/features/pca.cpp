#include "core/features/pca.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <random>
#include <stdexcept>

#include "core/io/float16.h"

namespace proreff {

PcaBasis fitPcaHalf(const uint16_t* embeddings, size_t n, int dim, int k, size_t maxSamples,
                    uint64_t seed) {
    if (n == 0) throw std::invalid_argument("PCA of no embeddings");
    if (k < 1 || k > dim) throw std::invalid_argument("PCA: k must be in 1..dim");
    std::vector<size_t> rows(n);
    for (size_t i = 0; i < n; ++i) rows[i] = i;
    if (n > maxSamples) {
        std::mt19937_64 rng(seed);
        std::shuffle(rows.begin(), rows.end(), rng);
        rows.resize(maxSamples);
    }
    Eigen::MatrixXf x(dim, static_cast<Eigen::Index>(rows.size()));
    for (size_t c = 0; c < rows.size(); ++c)
        halvesToFloats(embeddings + rows[c] * size_t(dim), x.col(Eigen::Index(c)).data(),
                       size_t(dim));
    PcaBasis basis;
    basis.mean = x.rowwise().mean();
    x.colwise() -= basis.mean;
    const Eigen::MatrixXf cov =
        (x * x.transpose()) / float(std::max<Eigen::Index>(1, x.cols() - 1));
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXf> eig(cov);
    basis.components = eig.eigenvectors().rightCols(k).rowwise().reverse();
    basis.variance = eig.eigenvalues().tail(k).reverse();
    return basis;
}

std::vector<Eigen::Vector3f> pcaColorsHalf(const PcaBasis& basis, const uint16_t* embeddings,
                                           size_t n, int dim) {
    const int k = std::min<int>(3, int(basis.components.cols()));
    std::vector<Eigen::Vector3f> coords(n, Eigen::Vector3f::Zero());
    if (n == 0) return coords;
    Eigen::VectorXf e(dim);
    for (size_t i = 0; i < n; ++i) {
        halvesToFloats(embeddings + i * size_t(dim), e.data(), size_t(dim));
        coords[i].head(k) = basis.components.leftCols(k).transpose() * (e - basis.mean);
    }
    for (int c = 0; c < k; ++c) {
        std::vector<float> v(n);
        for (size_t i = 0; i < n; ++i) v[i] = coords[i][c];
        std::sort(v.begin(), v.end());
        const float lo = v[size_t(0.02 * double(n - 1))], hi = v[size_t(0.98 * double(n - 1))];
        const float span = std::max(hi - lo, 1e-6f);
        for (auto& p : coords) p[c] = std::clamp((p[c] - lo) / span, 0.f, 1.f);
    }
    return coords;
}

}  // namespace proreff
