#pragma once
// A clustering reduced to what the angular Wasserstein distance needs: unit centroids, the
// angular standard deviation of each cluster (core/cluster/angular_stats.h) and cluster sizes.
#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/cluster/spherical_kmeans.h"

namespace proreff {

struct ClusterSummary {
    /// K x E, unit rows.
    Eigen::MatrixXf centroids;
    /// K angular standard deviations (radians), over the assigned rows (all of them, or the
    /// clustered sample with KMeansOptions::assignAll = false).
    Eigen::VectorXf sigma;
    /// K cluster sizes (of the full set, or of the sample with KMeansOptions::assignAll = false).
    std::vector<int> sizes;
};

/// Spherical K-means (options as in sphericalKMeans) of n rows of E floats, then sigma per
/// cluster over all n points. Throws std::invalid_argument like sphericalKMeans.
ClusterSummary summarize(const float* rows, size_t n, int E, const KMeansOptions& options = {});
/// The same on float16 bit patterns (converted in blocks).
ClusterSummary summarize(const uint16_t* halves, size_t n, int E,
                         const KMeansOptions& options = {});
/// The summary of an existing clustering.
ClusterSummary summarize(const KMeansResult& clustering);

}  // namespace proreff
