#pragma once
// The angular standard deviation of a cluster (the paper's "angular standard deviation per
// cluster"): for cluster k with unit centroid c_k and points x (used as x / |x|),
//     theta(x) = arccos(<x / |x|, c_k>)                           (radians, in [0, pi])
//     sigma_k  = sqrt( (1 / |C_k|) * sum_{x in C_k} theta(x)^2 )
// i.e. the root mean square geodesic angle to the centroid (the spread about the centroid,
// not about the mean angle). theta is evaluated as 2 asin(|x / |x| - c_k| / 2), which equals
// the arccos but keeps small angles exact in float. An empty cluster has sigma 0. The mean is
// accumulated in double.
#include <Eigen/Core>
#include <cstddef>
#include <vector>

namespace proreff {

/// sigma_k from each point's angle to its own centroid (as KMeansResult::angles gives them).
/// Throws std::invalid_argument when the sizes differ or an assignment is outside [0, k).
Eigen::VectorXf angularSigmaFromAngles(const std::vector<float>& angles,
                                       const std::vector<int>& assignment, int k);

/// sigma_k from n rows of dim floats (row-major) and centroids (K x dim; normalised here).
/// Throws std::invalid_argument on a size mismatch, an assignment outside [0, K) or a row or
/// centroid of zero norm.
Eigen::VectorXf angularSigma(const float* rows, size_t n, int dim, const Eigen::MatrixXf& centroids,
                             const std::vector<int>& assignment);

}  // namespace proreff
