#pragma once
// Training of the field f (and the alignment network g) on triplet batches: batched forward,
// the cosine NLL  (1 - cos(q', mu))^2 / (2 sigma^2) + 0.5 log sigma^2  averaged over the batch,
// hand-written backward (through mu's L2-normalisation, Rodrigues' rotation and g) and Adam.
#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "core/field/adam.h"
#include "core/field/align_model.h"
#include "core/field/field_model.h"
#include "core/field/triplet_batch.h"

namespace proreff {

class FieldKernel;

struct TrainerOptions {
    AdamOptions adam;  ///< the same options for f and g
    int threads = 0;   ///< <= 0: OpenMP's default (OMP_NUM_THREADS or all cores)
    int chunk = 1024;  ///< triplets per GEMM block; memory ~ 12 x 256 x chunk floats per thread
    /// The head through 256 x 256 products (FieldKernel::setFactoredHead). Default true.
    bool factoredHead = true;
    /// "fp32", "bf16" or "auto" (FieldKernel::setPrecision). Default fp32.
    std::string precision = "fp32";
};

/// Per-triplet results of a forward pass.
struct TripletOutputs {
    Eigen::MatrixXf mu;         ///< E x T unit vectors
    Eigen::VectorXf var;        ///< T, sigma^2
    Eigen::VectorXf loss;       ///< T, the cosine NLL of each triplet
    Eigen::Matrix3Xf rotation;  ///< 3 x T axis-angle from g (zero without alignment)
};

class FieldTrainer {
  public:
    /// `align` may be null (no alignment). Both models must outlive the trainer and share E.
    /// Throws UsageError when their embedding sizes differ.
    FieldTrainer(FieldModel& field, AlignModel* align, TrainerOptions options = {});
    ~FieldTrainer();

    /// Gradients of the mean loss, then one Adam step for f (and g). Returns the loss before
    /// the step. Throws UsageError on an invalid batch or one of another embedding size.
    float step(const TripletBatch& batch);

    /// Mean loss; fills fieldGradient() and alignGradient() without changing the models.
    float computeGradients(const TripletBatch& batch);

    /// Mean loss of the batch under the current parameters; per-triplet results if `out`.
    float evaluate(const TripletBatch& batch, TripletOutputs* out = nullptr);

    const std::vector<float>& fieldGradient() const { return fieldGrad_; }
    const std::vector<float>& alignGradient() const { return alignGrad_; }
    Adam& fieldOptimizer() { return fieldAdam_; }
    Adam& alignOptimizer() { return alignAdam_; }
    int threads() const;
    /// What the kernel runs: "fp32" or "bf16".
    std::string precision() const;

  private:
    void check(const TripletBatch& batch) const;

    FieldModel& field_;
    AlignModel* align_;
    std::unique_ptr<FieldKernel> kernel_;
    std::vector<float> fieldGrad_, alignGrad_;
    Adam fieldAdam_, alignAdam_;
};

}  // namespace proreff
