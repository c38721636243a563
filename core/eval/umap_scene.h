#pragma once
// The data of the paper's UMAP figure: around one query point of one val viewpoint (the
// per-viewpoint protocol's scene, cluster_eval.h; the viewpoint and the query drawn seeded), the
// ground-truth embeddings (the viewpoint's points within `radius`, a seeded subsample of `cap`),
// the base field's predictions and the aligned field's (oracle g) at the same offsets, each set
// clustered into K (spherical k-means) and laid out by one joint UMAP (core/cluster/umap.h), so
// the sets share one map; each centroid is drawn at the mean of its cluster's laid-out points.
// Without fields: a seeded sample of a whole cloud, clustered and laid out (a map of any feature
// cloud).
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "core/eval/field_predictor.h"
#include "core/features/feature_store.h"

namespace proreff {

struct UmapSceneOptions {
    float radius = 3.f;  ///< GT radius, metres. Default 3.
    size_t cap = 600;    ///< points per set at most. Default 600.
    int k = 10;          ///< clusters per set. Default 10.
    uint64_t seed = 0;
    int threads = 2;
};

/// One set of embeddings on the shared map.
struct UmapSet {
    std::string name;                ///< "ground truth", "base", "aligned", or the cloud's
    Eigen::MatrixX2f points;         ///< layout of the set's embeddings
    std::vector<int> cluster;        ///< each point's cluster (of the set's own k-means)
    Eigen::MatrixX2f centroids;      ///< each cluster's mean laid-out point (NaN when empty)
    double meanAngleToCentroid = 0;  ///< radians: how spread the set is on the sphere
};

struct UmapScene {
    int viewpoint = -1;  ///< -1: the whole-cloud map
    size_t queryPoint = 0;
    std::vector<UmapSet> sets;
};

/// The query figure's sets: ground truth, then base and aligned where the predictor has them.
/// Throws DataError naming the cloud when its E differs from the predictor's or no viewpoint has
/// K points near a candidate query.
UmapScene umapQueryScene(const StoredFeatureCloud& cloud, FieldPredictor& predictor,
                         const UmapSceneOptions& options);

/// A seeded sample of `cap` points of the cloud, clustered into K and laid out.
UmapScene umapCloudScene(const StoredFeatureCloud& cloud, const UmapSceneOptions& options);

}  // namespace proreff
