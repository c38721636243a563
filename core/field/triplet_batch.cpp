#include "core/field/triplet_batch.h"

#include <algorithm>
#include <numeric>

#include <string>

#include "core/errors.h"

namespace proreff {

TripletBatchView kernelView(const TripletBatch& b) {
    TripletBatchView v;
    v.dim = b.dim();
    v.numPoints = b.numPoints();
    v.points = b.points.data();
    v.numTriplets = b.numTriplets();
    v.qIndex = b.qIndex.data();
    v.tIndex = b.tIndex.data();
    v.offsets = b.offsets.data();
    return v;
}

void TripletBatch::validate() const {
    const std::size_t t = qIndex.size();
    if (tIndex.size() != t || std::size_t(offsets.cols()) != t) {
        throw UsageError("triplet batch: " + std::to_string(t) + " query indices, " +
                         std::to_string(tIndex.size()) + " target indices and " +
                         std::to_string(offsets.cols()) + " offsets disagree");
    }
    if (points.rows() < 1) throw UsageError("triplet batch: embeddings have no rows");
    const int p = numPoints();
    for (std::size_t i = 0; i < t; ++i) {
        if (qIndex[i] < 0 || qIndex[i] >= p || tIndex[i] < 0 || tIndex[i] >= p) {
            throw UsageError("triplet batch: triplet " + std::to_string(i) +
                             " indexes a point outside 0.." + std::to_string(p - 1));
        }
    }
    if (!offsets.allFinite()) throw UsageError("triplet batch: offsets are not finite");
}

void TripletBatch::addViewpoint(const Eigen::MatrixXf& features,
                                const Eigen::Matrix3Xf& positions) {
    const int n = int(features.cols());
    if (positions.cols() != n) {
        throw UsageError("triplet batch: " + std::to_string(n) + " features but " +
                         std::to_string(positions.cols()) + " positions");
    }
    if (points.size() > 0 && points.rows() != features.rows()) {
        throw UsageError("triplet batch: embedding size " + std::to_string(features.rows()) +
                         " differs from " + std::to_string(points.rows()));
    }
    const int base = numPoints();
    const int t0 = numTriplets();
    Eigen::MatrixXf grown(features.rows(), base + n);
    grown.leftCols(base) = points;
    grown.rightCols(n) = features;
    points.swap(grown);
    const std::size_t total = std::size_t(t0) + std::size_t(n) * n;
    qIndex.reserve(total);
    tIndex.reserve(total);
    offsets.conservativeResize(3, Eigen::Index(total));
    Eigen::Index k = t0;
    for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) {
            qIndex.push_back(base + i);
            tIndex.push_back(base + j);
            offsets.col(k++) = positions.col(j) - positions.col(i);
        }
    }
}

void TripletBatch::permuteQueries(std::mt19937_64& rng) {
    std::vector<int> perm(static_cast<size_t>(numPoints()));
    std::iota(perm.begin(), perm.end(), 0);
    std::shuffle(perm.begin(), perm.end(), rng);
    for (int& q : qIndex) q = perm[size_t(q)];
}

TripletBatch randomTripletBatch(int embeddingDim, int viewpoints, int pointsPerViewpoint,
                                std::mt19937& rng) {
    std::normal_distribution<float> gauss(0.f, 1.f);
    std::uniform_real_distribution<float> uni(-2.f, 2.f);
    TripletBatch batch;
    batch.points.resize(embeddingDim, 0);
    for (int v = 0; v < viewpoints; ++v) {
        Eigen::MatrixXf f(embeddingDim, pointsPerViewpoint);
        Eigen::Matrix3Xf p(3, pointsPerViewpoint);
        for (int i = 0; i < pointsPerViewpoint; ++i) {
            for (int e = 0; e < embeddingDim; ++e) f(e, i) = gauss(rng);
            f.col(i).normalize();
            for (int d = 0; d < 3; ++d) p(d, i) = uni(rng);
        }
        batch.addViewpoint(f, p);
    }
    return batch;
}

}  // namespace proreff
