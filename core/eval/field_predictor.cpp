#include "core/eval/field_predictor.h"

#include <string>

#include "core/errors.h"
#include "core/field/rodrigues.h"

namespace proreff {

FieldPredictor::FieldPredictor(FieldModel* base, FieldModel* aligned, AlignModel* align,
                               int threads) {
    if (!base && !aligned) throw UsageError("evaluation: no field to evaluate");
    if (aligned && !align) throw UsageError("evaluation: the aligned field has no alignment net");
    dim_ = base ? base->embeddingDim() : aligned->embeddingDim();
    if (base && aligned && base->embeddingDim() != aligned->embeddingDim()) {
        throw UsageError(
            "evaluation: the base field has E=" + std::to_string(base->embeddingDim()) +
            " but the aligned field E=" + std::to_string(aligned->embeddingDim()));
    }
    TrainerOptions options;
    options.threads = threads;
    if (base) base_ = std::make_unique<FieldTrainer>(*base, nullptr, options);
    if (aligned) {
        aligned_ = std::make_unique<FieldTrainer>(*aligned, align, options);
        alignedOriginal_ = std::make_unique<FieldTrainer>(*aligned, nullptr, options);
    }
}

FieldPredictor::~FieldPredictor() = default;

bool FieldPredictor::available(EvalConfig config) const {
    if (needsBaseModel(config)) return bool(base_);
    if (needsAlignedModel(config)) return bool(aligned_);
    return config != EvalConfig::Empirical;
}

Eigen::MatrixXf FieldPredictor::predict(EvalConfig config, const TripletBatch& batch,
                                        Eigen::Matrix3Xf* seenOffsets) {
    FieldTrainer* trainer = nullptr;
    if (config == EvalConfig::Base) trainer = base_.get();
    if (config == EvalConfig::Aligned) trainer = aligned_.get();
    if (config == EvalConfig::AlignedOriginal) trainer = alignedOriginal_.get();
    if (!isPointwiseConfig(config) || !trainer) {
        throw UsageError(std::string("evaluation: configuration ") + evalConfigName(config) +
                         " cannot be predicted from a triplet batch here");
    }
    TripletOutputs out;
    trainer->evaluate(batch, &out);
    if (seenOffsets) {
        *seenOffsets = batch.offsets;
        if (config == EvalConfig::Aligned) {
            for (Eigen::Index t = 0; t < batch.offsets.cols(); ++t) {
                const Eigen::Vector3f r = out.rotation.col(t);
                const Eigen::Vector3f v = batch.offsets.col(t);
                rodriguesRotate(r.data(), v.data(), seenOffsets->col(t).data());
            }
        }
    }
    return std::move(out.mu);
}

TripletBatch queryBatch(const Eigen::VectorXf& q, const Eigen::MatrixXf& targets,
                        const Eigen::Matrix3Xf& offsets) {
    if (targets.cols() != offsets.cols() || (targets.cols() > 0 && targets.rows() != q.size())) {
        throw UsageError("query batch: " + std::to_string(targets.cols()) + " targets of size " +
                         std::to_string(targets.rows()) + ", " + std::to_string(offsets.cols()) +
                         " offsets, query of size " + std::to_string(q.size()));
    }
    TripletBatch batch;
    const int n = int(targets.cols());
    batch.points.resize(q.size(), n + 1);
    batch.points.col(0) = q;
    batch.points.rightCols(n) = targets;
    batch.qIndex.assign(size_t(n), 0);
    batch.tIndex.resize(size_t(n));
    for (int j = 0; j < n; ++j) batch.tIndex[size_t(j)] = j + 1;
    batch.offsets = offsets;
    return batch;
}

std::vector<float> targetCosines(const Eigen::MatrixXf& mu, const TripletBatch& batch) {
    std::vector<float> out(batch.tIndex.size());
    for (size_t t = 0; t < out.size(); ++t) {
        const auto target = batch.points.col(batch.tIndex[t]);
        const float norm = target.norm() * mu.col(long(t)).norm();
        out[t] = norm > 0 ? mu.col(long(t)).dot(target) / norm : 0.f;
    }
    return out;
}

}  // namespace proreff
