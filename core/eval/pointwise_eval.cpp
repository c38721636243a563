#include "core/eval/pointwise_eval.h"

#include <string>

#include "core/errors.h"
#include "core/field/triplet_sampler.h"

namespace proreff {
namespace {

constexpr uint64_t kSaltEval = 3;  // training uses 1 (train) and 2 (val)

TripletSampler sampler(const std::vector<std::shared_ptr<const StoredFeatureCloud>>& clouds,
                       const PointwiseOptions& options) {
    TripletSamplerOptions so;
    so.points = options.points;
    so.jitter = 0.f;
    so.rotate = false;
    so.seed = options.seed;
    return TripletSampler(clouds, so);
}

}  // namespace

size_t pointwiseViewpointCount(const std::vector<std::shared_ptr<const StoredFeatureCloud>>& clouds,
                               const PointwiseOptions& options) {
    return sampler(clouds, options).subset(options.viewpoints, kSaltEval).size();
}

PointwiseResult pointwiseEval(const std::vector<std::shared_ptr<const StoredFeatureCloud>>& clouds,
                              FieldPredictor& predictor, const std::vector<EvalConfig>& configs,
                              const PointwiseOptions& options, const Eigen::VectorXf& trainMean,
                              const std::function<void()>& progress) {
    for (EvalConfig c : configs) {
        if (c == EvalConfig::TrainMean && trainMean.size() == predictor.dim()) continue;
        if (!isPointwiseConfig(c) || !predictor.available(c))
            throw UsageError(std::string("pointwise evaluation: configuration ") +
                             evalConfigName(c) + " is not available");
    }
    for (const auto& cloud : clouds) {
        if (cloud->dim() != predictor.dim())
            throw DataError(cloud->meta().encoder + " feature cloud",
                            "E=" + std::to_string(cloud->dim()) +
                                " but the model has E=" + std::to_string(predictor.dim()));
    }
    const TripletSampler s = sampler(clouds, options);
    PointwiseResult result;
    for (size_t k : s.subset(options.viewpoints, kSaltEval)) {
        TripletBatch batch;
        s.addViewpoint(batch, k, -1, false);
        for (EvalConfig c : configs) {
            const std::vector<float> cos =
                c == EvalConfig::TrainMean
                    ? targetCosines(trainMean.replicate(1, batch.numTriplets()), batch)
                    : targetCosines(predictor.predict(c, batch), batch);
            auto& all = result.cosines[c];
            all.insert(all.end(), cos.begin(), cos.end());
        }
        result.triplets += size_t(batch.numTriplets());
        ++result.viewpoints;
        if (progress) progress();
    }
    return result;
}

}  // namespace proreff
