#pragma once
// Does a field use its query? Measured per target category c on the evaluated buildings:
//   t_c  its text query (the encoder's text embedding),
//   i_c  its image query: the normalised mean embedding of the points inside c's object boxes
//        (grown by `margin`),
//   n_c  its ground-truth neighbourhood: the normalised mean embedding of the points within
//        `radius` of one of c's boxes but inside none of them (what surrounds c, not c itself),
//   m(q) a configuration's sphere mean for a query q: the normalised mean of the predicted mu at
//        `offsets` offsets uniform on the sphere of `radius` (seeded, the same for every query).
// Configurations: "base-sphere" and "aligned-sphere" (each field at the sphere offsets, the
// aligned one without g, as the agent queries it) and the reference "query" (m(q) = q: what the
// raw query gives, i.e. a field that echoes its query), and, given the empirical ceiling's table,
// "empirical" (what a perfect field trained on the train split predicts for the probe's
// category: the field's ceiling). Per configuration and query kind:
//   (a) the mean pairwise cosine of m(q_c) over pairs of categories (1 for a field that ignores
//       its query), beside the same figure for the queries and for the neighbourhoods;
//   (b) neighbourhood retrieval: c is retrieved at rank r when n_c is the r-th most similar of
//       all n_c' to m(q_c); top-1 and top-5 shares (chance 1 / categories);
//   (d) the K spherical k-means clusters of the pooled neighbourhood points (a seeded uniform
//       sample of `offsets` per category); the share of the pooled predictions (every category's
//       sphere predictions) whose nearest of those clusters is the most popular one (1: every
//       query predicts the same kind of surroundings), beside the same share for the pooled
//       neighbourhood points themselves.
// Categories without object points or without neighbourhood points are left out and counted.
#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "core/eval/cluster_eval.h"
#include "core/field/ceiling_table.h"
#include "core/field/field_model.h"
#include "core/matterport/house.h"

namespace proreff {

struct QueryDependenceOptions {
    float radius = 1.f;    ///< neighbourhood and sphere radius, metres. Default 1.
    float margin = 0.05f;  ///< box growth for "inside an object", metres. Default 0.05.
    int offsets = 256;     ///< sphere offsets per query. Default 256.
    int k = 10;            ///< clusters for the largest-cluster share. Default 10.
    uint64_t seed = 0;
    int threads = 2;
};

/// The probes of one category over all scenes.
struct CategoryProbe {
    std::string category;
    Eigen::VectorXf text, image, neighbourhood;  ///< unit vectors (image/neighbourhood: E)
    Eigen::MatrixXf neighbourhoodSample;  ///< E x min(offsets, points): a seeded uniform sample
    size_t objects = 0, objectPoints = 0, neighbourhoodPoints = 0;
};

struct RetrievalScore {
    double top1 = 0, top5 = 0;  ///< shares of the probes
    double meanRank = 0;        ///< 1 = best
};

struct QueryDependenceRow {
    std::string config;  ///< "base-sphere", "aligned-sphere", "query"
    std::string query;   ///< "text" or "image"
    double pairwiseCosine = 0;
    RetrievalScore retrieval;
    double largestClusterShare = 0;
};

struct QueryDependenceResult {
    std::vector<CategoryProbe> probes;       ///< the categories used, in the order given
    std::vector<std::string> leftOut;        ///< categories without object or neighbourhood points
    double textPairwiseCosine = 0;           ///< mean cos(t_c, t_c') over pairs
    double imagePairwiseCosine = 0;          ///< mean cos(i_c, i_c')
    double neighbourhoodPairwiseCosine = 0;  ///< mean cos(n_c, n_c')
    double neighbourhoodLargestClusterShare = 0;
    std::vector<QueryDependenceRow> rows;
    double chance() const { return probes.empty() ? 0.0 : 1.0 / double(probes.size()); }
};

/// The probes of `categories` (text queries from `texts`, which must hold each of them, of
/// width E) over the scenes and their houses (index-aligned). Throws UsageError when sizes
/// disagree or a text query is missing or has another width.
std::vector<CategoryProbe> categoryProbes(const std::vector<EvalScene>& scenes,
                                          const std::vector<House>& houses,
                                          const std::vector<std::string>& categories,
                                          const std::map<std::string, Eigen::VectorXf>& texts,
                                          const QueryDependenceOptions& options,
                                          std::vector<std::string>* leftOut = nullptr);

/// Predictions mu (E x n, unit columns) for a unit query q at n offsets (3 x n).
using SpherePredictor =
    std::function<Eigen::MatrixXf(const Eigen::VectorXf& q, const Eigen::Matrix3Xf& offsets)>;
struct NamedPredictor {
    std::string name;
    SpherePredictor predict;
};
/// A field queried at the offsets as they are (no alignment).
SpherePredictor fieldSpherePredictor(const FieldModel& field);
/// The reference "query": every prediction is q itself.
SpherePredictor echoPredictor();
/// The ceiling "empirical": for the probe whose text or image query q is, the empirical field's
/// summary (core/field/ceiling_table.h) at the table's level nearest to `radius`: its centroids,
/// each repeated in proportion to its cluster size over the n predictions; q itself (as
/// "query") for a category the table lacks. Throws UsageError when q is no probe's query.
SpherePredictor empiricalPredictor(const CeilingTable& table,
                                   const std::vector<CategoryProbe>& probes, float radius);

/// The figures above for the probes, a row per predictor and query kind (text, image). Throws
/// UsageError for fewer than 2 probes, or a prediction of the wrong shape.
QueryDependenceResult queryDependence(std::vector<CategoryProbe> probes,
                                      const std::vector<NamedPredictor>& predictors,
                                      const QueryDependenceOptions& options);

/// Rank (1 = best) of `self` among the columns of `candidates` by cosine to `prediction`
/// (ties count against it: a constant prediction ranks last among equals).
int retrievalRank(const Eigen::VectorXf& prediction, const Eigen::MatrixXf& candidates, int self);

}  // namespace proreff
