#pragma once
// The angular standard deviation of a cluster (the paper's "angular standard deviation per
// cluster"): for cluster k with unit centroid c_k and points x (used as x / |x|),
//     theta(x) = arccos(<x / |x|, c_k>)                           (radians, in [0, pi])
//     sigma_k  = sqrt( (1 / |C_k|) * sum_{x in C_k} theta(x)^2 )
// i.e. the root mean square geodesic angle to the centroid (the spread about the centroid,
// not about the mean angle). An empty cluster has sigma 0; the mean is accumulated in double.
// theta is evaluated so that small angles stay exact in float (arccos of a float dot product
// is off by up to ~3e-4 near 0): angularSigma uses 2 asin(|x / |x| - c_k| / 2) throughout;
// KMeansResult::angles (hence summarize) use it below 0.14 rad and arccos above (error
// <= ~1e-5).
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
