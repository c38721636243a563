#pragma once
// UMAP (McInnes, Healy & Melville 2018), written here for the figures: a 2-D layout of n points
// that keeps their neighbourhoods. The steps, as in the paper:
//   1. the k nearest neighbours of every point (exact, brute force; cosine or Euclidean);
//   2. the fuzzy simplicial set: per point rho_i = the distance to its nearest neighbour and
//      sigma_i (binary search) with sum_j exp(-(d_ij - rho_i) / sigma_i) = log2(k); memberships
//      w_ij = exp(-(d_ij - rho_i) / sigma_i), symmetrised by the fuzzy union w + w' - w w';
//   3. initialisation: the data's first two principal components, scaled to [-10, 10];
//   4. the layout: SGD on the fuzzy cross-entropy with the low-dimensional similarity
//      1 / (1 + a d^(2b)) (a, b fitted to min_dist), each edge sampled in proportion to its
//      membership, `negativeSamples` random repulsions per attraction, a learning rate falling
//      linearly to 0.
// Single-threaded and seeded: the same input and options give the same layout.
#include <Eigen/Core>
#include <cstddef>
#include <cstdint>

namespace proreff {

struct UmapOptions {
    int neighbors = 15;       ///< k. Default 15.
    float minDist = 0.1f;     ///< how tightly points may pack. Default 0.1.
    int epochs = 300;         ///< SGD epochs. Default 300.
    int negativeSamples = 5;  ///< repulsions per attraction. Default 5.
    float learningRate = 1.f;
    bool cosine = true;  ///< cosine distance (1 - cos); false: Euclidean
    uint64_t seed = 0;
};

/// n x 2 layout of n rows of `dim` floats (row-major). Throws UsageError when n < 3, dim < 1,
/// neighbors < 2 or >= n, epochs < 1, or a row is not finite (or zero, with cosine).
Eigen::MatrixX2f umapLayout(const float* rows, size_t n, int dim, const UmapOptions& options = {});

/// The a, b of 1 / (1 + a d^(2b)) closest (least squares on d in (0, 3]) to 1 for d <= minDist
/// and exp(-(d - minDist)) beyond: about (1.58, 0.90) for min_dist 0.1.
Eigen::Vector2f umapCurve(float minDist);

/// Mean share of each point's k nearest neighbours in the input that are also among its k
/// nearest in the layout (1: every neighbourhood kept).
double neighbourhoodPreservation(const float* rows, size_t n, int dim,
                                 const Eigen::MatrixX2f& layout, int k, bool cosine = true);

}  // namespace proreff
