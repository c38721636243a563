#pragma once
// The fields of the evaluation behind one interface: for a batch of triplets (q_i, v, q_j) the
// mean direction mu a configuration predicts (eval_config.h), computed by the training kernel
// (the same forward pass training uses, no augmentation).
#include <Eigen/Core>
#include <memory>
#include <vector>

#include "core/eval/eval_config.h"
#include "core/field/align_model.h"
#include "core/field/field_model.h"
#include "core/field/field_trainer.h"
#include "core/field/triplet_batch.h"

namespace proreff {

class FieldPredictor {
  public:
    /// `base` and `aligned` may be null (their configurations are then unavailable); `align`
    /// is required with `aligned`. The models must outlive the predictor. Throws UsageError when
    /// both fields are null, `aligned` lacks `align`, or the embedding sizes differ.
    FieldPredictor(FieldModel* base, FieldModel* aligned, AlignModel* align, int threads = 2);
    ~FieldPredictor();

    int dim() const { return dim_; }
    /// Whether the configuration can be computed from the models (random and mean: always;
    /// empirical: never, it is no model's).
    bool available(EvalConfig config) const;

    /// mu (E x T, unit columns) of `config` (base, aligned or aligned-original) for every
    /// triplet of the batch. For aligned, `seenOffsets` (if given) receives R(g(q_i, v, q_j)) v,
    /// the offsets f was queried at; for the others the batch's offsets. Throws UsageError for
    /// an unavailable or non-field configuration (aligned-sphere is aligned-original at sphere
    /// offsets: use that).
    Eigen::MatrixXf predict(EvalConfig config, const TripletBatch& batch,
                            Eigen::Matrix3Xf* seenOffsets = nullptr);

  private:
    int dim_ = 0;
    std::unique_ptr<FieldTrainer> base_, aligned_, alignedOriginal_;
};

/// A batch of triplets for one query: points = [q | targets], every triplet (0, 1 + j) with
/// offset column j. Throws UsageError when sizes disagree.
TripletBatch queryBatch(const Eigen::VectorXf& q, const Eigen::MatrixXf& targets,
                        const Eigen::Matrix3Xf& offsets);

/// cos(mu_t, q_{tIndex[t]}) for every triplet (targets normalised here; a zero target gives 0).
std::vector<float> targetCosines(const Eigen::MatrixXf& mu, const TripletBatch& batch);

}  // namespace proreff
