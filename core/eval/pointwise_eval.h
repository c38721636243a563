#pragma once
// The pointwise evaluation (protocol (a)): on the val viewpoints, exactly the training triplets
// (core/field/triplet_sampler.h: N points sampled from each viewpoint's own observation, all N^2
// triplets (q_i, p_j - p_i, q_j), i = j included) drawn as training's validation draws them
// (epoch -1) but WITHOUT augmentation (no rotation, no perturbation); per configuration the
// cosine similarity cos(mu, q_j) of every triplet. As a reference, `train-mean` (the train scenes'
// mean embedding as every prediction) can be evaluated on the same triplets.
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <vector>

#include "core/eval/eval_config.h"
#include "core/eval/field_predictor.h"
#include "core/features/feature_store.h"

namespace proreff {

struct PointwiseOptions {
    int points = 200;    ///< N per viewpoint. Default 200.
    int viewpoints = 0;  ///< at most this many viewpoints (a seeded choice); 0: all. Default 0.
    uint64_t seed = 0;   ///< the sampler's seed
};

struct PointwiseResult {
    std::map<EvalConfig, std::vector<float>> cosines;  ///< per configuration, every triplet
    size_t viewpoints = 0;
    size_t triplets = 0;  ///< per configuration
};

/// The viewpoints the evaluation uses (indices into a TripletSampler over `clouds`).
size_t pointwiseViewpointCount(const std::vector<std::shared_ptr<const StoredFeatureCloud>>& clouds,
                               const PointwiseOptions& options);

/// Runs protocol (a) for `configs` (base, aligned, aligned-original, each available in the
/// predictor, and mean, which needs `trainMean` of size E). `progress` (optional) is called
/// after each viewpoint. Throws UsageError for another configuration, DataError when a cloud's
/// E differs from the predictor's.
PointwiseResult pointwiseEval(const std::vector<std::shared_ptr<const StoredFeatureCloud>>& clouds,
                              FieldPredictor& predictor, const std::vector<EvalConfig>& configs,
                              const PointwiseOptions& options,
                              const Eigen::VectorXf& trainMean = {},
                              const std::function<void()>& progress = {});

}  // namespace proreff
