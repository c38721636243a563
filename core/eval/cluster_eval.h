#pragma once
// The clustering-based evaluation of the paper (protocol (b)). A scene is, under the paper's
// protocol (Viewpoint, the default), the points of one val viewpoint (its 360-degree observation;
// all viewpoints of the val buildings, or a seeded sample of `scenes`), or under the Building
// protocol a whole val building. Per scene: its mean embedding; candidate query points = the
// `candidateFraction` (20%) of the scene's points with the lowest cosine to it; `queries`
// distinct candidates drawn (seeded; the paper: 1); ground truth = the embeddings of the scene's
// points within `radius` metres of the query point (the query point included), a seeded
// subsample of `gtCap` when more; a query with fewer than K GT points is skipped and counted.
// Each configuration predicts one embedding per GT point (eval_config.h; the *-sphere
// configurations, random and scene-sample draw as many as there are GT points) and
//   D = angularWasserstein(summarize(predictions), summarize(GT))   (K clusters, radians),
// recorded with its centroid and spread terms. The mean baselines' predictions are all
// identical: spherical K-means then returns K equal centroids with sigma 0, so D is the mean over
// the GT clusters of (angle(mean, GT centroid) + GT sigma): a point mass's distance to the GT.
#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/cluster/angular_wasserstein.h"
#include "core/cluster/cluster_summary.h"
#include "core/eval/eval_config.h"
#include "core/eval/field_predictor.h"
#include "core/features/feature_store.h"

namespace proreff {

enum class EvalProtocol { Viewpoint, Building };

/// "viewpoint", "building"; and back (nullopt for another name).
const char* evalProtocolName(EvalProtocol p);
std::optional<EvalProtocol> evalProtocolFromName(const std::string& name);

struct ClusterEvalOptions {
    EvalProtocol protocol = EvalProtocol::Viewpoint;
    int scenes = 0;                  ///< Viewpoint: a seeded sample of this many scenes; 0: all
    int queries = 1;                 ///< per scene. Default 1 (the paper's).
    int k = 10;                      ///< clusters. Default 10.
    float radius = 3.f;              ///< GT radius and sphere radius, metres. Default 3.
    size_t gtCap = 4000;             ///< GT subsample size. Default 4000.
    double candidateFraction = 0.2;  ///< of the points most dissimilar to the scene mean
    uint64_t seed = 0;
    int threads = 2;
};

struct EvalScene {
    std::string scan;
    std::shared_ptr<const StoredFeatureCloud> cloud;
};

class NeighbourField;

struct ClusterQuery {
    std::string scan;
    int viewpoint = -1;  ///< the scene's viewpoint index in the cloud (-1: the whole building)
    size_t point = 0;    ///< query point index in the scan's cloud
    size_t gtCount = 0;  ///< GT points used (after the cap)
    std::map<EvalConfig, double> distance, centroidTerm, spreadTerm;
    size_t empiricalCovered = 0;  ///< GT offsets the empirical field's neighbours covered
};

struct ClusterEvalResult {
    std::vector<ClusterQuery> queries;  ///< evaluated queries, scene by scene
    size_t scenes = 0;                  ///< scenes evaluated
    size_t availableScenes = 0;         ///< scenes the protocol offers (before the sample)
    size_t drawn = 0;                   ///< queries drawn
    size_t skippedFewGt = 0;            ///< drawn queries with fewer than K GT points
};

/// The protocol's query candidates of one scene (point indices, increasing); the scene's
/// normalised mean embedding, which they are measured against, into `mean` when given.
std::vector<size_t> queryCandidates(const StoredFeatureCloud& cloud, double fraction,
                                    int threads = 2, Eigen::VectorXf* mean = nullptr);

/// The query points drawn for scene number `sceneIndex` (a seeded choice of
/// min(queries, candidates) distinct candidates, increasing).
std::vector<size_t> drawQueries(const std::vector<size_t>& candidates, int queries, uint64_t seed,
                                size_t sceneIndex);

/// The protocol's query candidates among `points` of a cloud (increasing); their normalised mean
/// embedding into `mean` when given.
std::vector<size_t> queryCandidates(const StoredFeatureCloud& cloud,
                                    const std::vector<size_t>& points, double fraction,
                                    Eigen::VectorXf* mean = nullptr);

/// The scenes the protocol evaluates, in order: (building index, viewpoint or -1). With
/// options.scenes > 0 under Viewpoint, a seeded sample of that many (in order).
std::vector<std::pair<size_t, int>> protocolScenes(const std::vector<EvalScene>& scenes,
                                                   const ClusterEvalOptions& options,
                                                   size_t* available = nullptr);

/// Runs the protocol for `configs` (each must be available in the predictor; train-mean needs
/// `trainMean`, size E; empirical needs `empirical`, of E). `progress` (optional) is called after
/// every drawn query. Throws UsageError for an unavailable configuration or K < 1.
ClusterEvalResult clusterEval(const std::vector<EvalScene>& scenes, FieldPredictor& predictor,
                              const Eigen::VectorXf& trainMean,
                              const std::vector<EvalConfig>& configs,
                              const ClusterEvalOptions& options,
                              const std::function<void()>& progress = {},
                              const NeighbourField* empirical = nullptr);

/// D (and its terms) between one set of predictions and the GT summary (E x n columns; K-means
/// seeded by `seed`). Throws std::invalid_argument like summarize when n < K.
WassersteinMatch clusterDistanceTerms(const Eigen::MatrixXf& predictions, const ClusterSummary& gt,
                                      int k, uint64_t seed, int threads = 2);
double clusterDistance(const Eigen::MatrixXf& predictions, const ClusterSummary& gt, int k,
                       uint64_t seed, int threads = 2);

}  // namespace proreff
