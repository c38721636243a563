#pragma once
// A training batch of triplets (q_i, v = p_j - p_i, q_j). Triplets index into one matrix of point
// embeddings, so work that depends only on a point (the q-parts of f's layers 0 and 5 and of g's
// first layer) is done once per point, not once per triplet.
#include <Eigen/Core>
#include <cstdint>
#include <random>
#include <vector>

#include "core/field/field_kernel.h"

namespace proreff {

struct TripletBatch {
    Eigen::MatrixXf points;    ///< E x P point embeddings (queries and targets)
    std::vector<int> qIndex;   ///< per triplet: the column of q
    std::vector<int> tIndex;   ///< per triplet: the column of the target q'
    Eigen::Matrix3Xf offsets;  ///< 3 x T: v for each triplet

    int dim() const { return int(points.rows()); }
    int numPoints() const { return int(points.cols()); }
    int numTriplets() const { return int(qIndex.size()); }

    /// Throws UsageError when sizes disagree or an index is out of range.
    void validate() const;

    /// Appends all N^2 triplets (i, j) of one viewpoint (including i = j, v = 0): `features` E x N
    /// embeddings at `positions` 3 x N. Throws UsageError on mismatched sizes.
    void addViewpoint(const Eigen::MatrixXf& features, const Eigen::Matrix3Xf& positions);

    /// Gives every triplet the query of another point of the batch (one uniform permutation of
    /// the points; v and q' kept): a field that ignores its query scores the same loss on the
    /// result, so the loss difference is what the field draws from q.
    void permuteQueries(std::mt19937_64& rng);
};

/// Random unit-embedding data: `viewpoints` groups of `pointsPerViewpoint` points in a 4 m cube,
/// all N^2 triplets per group. For benchmarks and tests.
/// The kernel's view of a batch (its arrays, not copied: valid while the batch lives).
TripletBatchView kernelView(const TripletBatch& batch);

TripletBatch randomTripletBatch(int embeddingDim, int viewpoints, int pointsPerViewpoint,
                                std::mt19937& rng);

}  // namespace proreff
