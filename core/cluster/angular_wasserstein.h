#pragma once
// The clustering-based angular Wasserstein distance of ProReFF between two point sets on the
// unit sphere, each summarised by K clusters (centroid a_i, angular standard deviation s_i):
//
//   1. cost(i, j) = arccos(<a_i, b_j>), the angle between the centroids (radians; evaluated
//      as 2 atan2(|a_i - b_j|, |a_i + b_j|) in double, exact near 0);
//   2. pi = the minimum-cost matching of the Hungarian algorithm on that cost, matching
//      K = min(Ka, Kb) pairs (the extra clusters of the larger summary are ignored);
//   3. D = (1 / K) * sum over matched pairs (i, pi(i)) of
//          ( arccos(<a_i, b_pi(i)>) + |s_a_i - s_b_pi(i)| ).
//
// Cluster sizes are NOT used: every matched pair weighs 1 / K, as in the paper's formula (the
// mean over the K clusters). D is in radians, >= 0, 0 for identical summaries and symmetric
// (up to ties in the matching).
#include <vector>

#include "core/cluster/cluster_summary.h"

namespace proreff {

struct WassersteinMatch {
    /// D as defined above, = centroidTerm + spreadTerm.
    double distance = 0.0;
    /// (1 / K) sum of the matched centroid angles, and (1 / K) sum of |s_a - s_b|.
    double centroidTerm = 0.0, spreadTerm = 0.0;
    /// For each cluster of a, the matched cluster of b, or -1 (only when Ka > Kb).
    std::vector<int> aToB;
};

/// D and the matching. Throws std::invalid_argument when a summary is empty, the centroid
/// widths differ, or sigma's length is not the number of centroids.
WassersteinMatch angularWassersteinMatch(const ClusterSummary& a, const ClusterSummary& b);
/// D only.
double angularWasserstein(const ClusterSummary& a, const ClusterSummary& b);

}  // namespace proreff
