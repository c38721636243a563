#pragma once
// Scene-level quantities of the predictive evaluation on stored feature clouds: mean embeddings,
// the query candidates of the paper's protocol (the points most dissimilar to the scene mean),
// the points within a radius, and seeded draws.
#include <Eigen/Core>
#include <cstdint>
#include <random>
#include <vector>

#include "core/features/feature_store.h"

namespace proreff {

/// The normalised mean of every point's embedding over the clouds (accumulated in double, in a
/// fixed order: independent of the thread count). Throws DataError naming the first cloud's
/// encoder when the clouds are empty, disagree on E, or the mean is the zero vector.
Eigen::VectorXf meanEmbedding(const std::vector<const StoredFeatureCloud*>& clouds,
                              int threads = 2);

/// cos(q_j, direction) for every point j of the cloud (embeddings normalised here).
std::vector<float> cosinesTo(const StoredFeatureCloud& cloud, const Eigen::VectorXf& direction,
                             int threads = 2);

/// The ceil(fraction * n) indices with the lowest values (ties: the lower index first), in
/// increasing index order. fraction in (0, 1]; default in the protocol 0.2. Throws UsageError
/// for a fraction outside (0, 1].
std::vector<size_t> lowestFraction(const std::vector<float>& values, double fraction);

/// Indices of the points within `radius` metres of p (|p_j - p| <= radius), increasing.
std::vector<size_t> pointsWithin(const StoredFeatureCloud& cloud, const Eigen::Vector3f& p,
                                 float radius);

/// Position of point i.
Eigen::Vector3f pointPosition(const StoredFeatureCloud& cloud, size_t i);
/// E x |indices| embeddings of the points (float32, as stored: unit up to float16 rounding).
Eigen::MatrixXf embeddingsOf(const StoredFeatureCloud& cloud, const std::vector<size_t>& indices);

/// The point indices of every viewpoint of the cloud (meta().viewpoints order), increasing.
std::vector<std::vector<size_t>> pointsByViewpoint(const StoredFeatureCloud& cloud);

/// `count` distinct elements of `items` drawn uniformly (all when count >= size), in increasing
/// order of position in `items`.
std::vector<size_t> sampleWithoutReplacement(const std::vector<size_t>& items, size_t count,
                                             std::mt19937_64& rng);
/// 3 x n offsets uniform on the sphere of `radius` (normalised Gaussians).
Eigen::Matrix3Xf sphereOffsets(size_t n, float radius, std::mt19937_64& rng);

/// A generator for the stream (seed, a, b): draws depend only on these, not on what else ran.
std::mt19937_64 evalRng(uint64_t seed, uint64_t a, uint64_t b);

}  // namespace proreff
