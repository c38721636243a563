#include "core/cluster/cluster_summary.h"

#include "core/cluster/angular_stats.h"

namespace proreff {

ClusterSummary summarize(const KMeansResult& clustering) {
    ClusterSummary s;
    s.centroids = clustering.centroids;
    s.sigma = angularSigmaFromAngles(clustering.angles, clustering.assignment,
                                     static_cast<int>(clustering.centroids.rows()));
    s.sizes = clustering.sizes;
    return s;
}

ClusterSummary summarize(const float* rows, size_t n, int E, const KMeansOptions& options) {
    return summarize(sphericalKMeans(rows, n, E, options));
}

ClusterSummary summarize(const uint16_t* halves, size_t n, int E, const KMeansOptions& options) {
    return summarize(sphericalKMeans(halves, n, E, options));
}

}  // namespace proreff
