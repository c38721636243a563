#pragma once
// The whole predictive evaluation of `proreff eval-field`: opens the split's feature clouds and
// the models, runs protocol (a) (pointwise_eval.h) and protocol (b) (cluster_eval.h) for every
// configuration the models allow (eval_config.h) and returns the report (eval_report.h).
// Model roles: --model with an alignment network is the aligned model (aligned, aligned-original,
// aligned-sphere); without one it is taken as the base model. --base is the base model (its
// alignment network, if any, is ignored). Configurations without their model are listed as
// skipped, with the reason.
#include <Eigen/Core>
#include <filesystem>
#include <map>
#include <string>

#include "core/eval/cluster_eval.h"
#include "core/eval/eval_report.h"
#include "core/eval/neighbour_field.h"
#include "core/eval/pointwise_eval.h"
#include "core/eval/query_dependence.h"
#include "core/features/encoder_role.h"

namespace proreff {

struct FieldEvaluationOptions {
    std::filesystem::path data, model, base;  ///< base: empty when not given
    /// The empirical ceiling's table (`proreff ceiling`): adds the query-dependence
    /// configuration "empirical". Empty (default): left out.
    std::filesystem::path empirical;
    /// The ceiling of D, configuration "empirical" (neighbour_field.h), runs when `empirical` or
    /// `empiricalData` is given: the train split of `empiricalData` (empty: `data`) looked up.
    std::filesystem::path empiricalData;
    NeighbourFieldOptions neighbourField;
    std::string split = "val";
    std::string encoder = kDinoRole;
    PointwiseOptions pointwise;
    ClusterEvalOptions cluster;
    int bins = 100;  ///< histogram bins over [-1, 1]. Default 100.
    /// Query dependence (query_dependence.h) for these categories with these text queries (of
    /// the evaluated encoder); left out (and listed as skipped) when empty.
    std::vector<std::string> categories;
    std::map<std::string, Eigen::VectorXf> texts;
    QueryDependenceOptions queryDependence;
    int threads = 2;
    bool progress = true;  ///< progress bars on stderr
};

/// Throws DataError naming the file: a missing data folder or model, a split with no scans, a
/// missing feature cloud, a model whose E differs from the clouds' (both named), a base model
/// of another E than the aligned one.
EvalReport evaluateField(const FieldEvaluationOptions& options);

/// The feature clouds of `scans` (DataError naming the folder when one was not extracted).
std::vector<EvalScene> openEvalScenes(const std::filesystem::path& data,
                                      const std::vector<std::string>& scans,
                                      const std::string& encoder);

}  // namespace proreff
