#pragma once
// One training run of the field (and the alignment network) as `proreff train` performs it:
// epochs over the train viewpoints in a seeded order, Adam steps of `batchViewpoints` whole
// viewpoints, validation losses, a JSON-lines log, and checkpoints every few minutes and at every
// epoch end, from which a resumed run continues bit-identically (same threads) to one that was
// never stopped: every draw depends only on (seed, epoch, viewpoint), and the checkpoint holds
// the weights, Adam's state and the position within the epoch in one atomically written file.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/features/feature_store.h"
#include "core/field/field_io.h"

namespace proreff {

struct TrainingRunOptions {
    int threads = 2;  ///< kernel threads (<= 0: OpenMP's default)
    /// The hidden layers' products: "auto" (bf16 where the CPU has AVX512-BF16, else fp32),
    /// "fp32" or "bf16" (FieldKernel::setPrecision). A resumed run equals an uninterrupted one
    /// of the same precision.
    std::string precision = "auto";
    double checkpointSeconds = 300;  ///< also at every epoch end and at a stop; 0: every step
    long maxSteps = 0;      ///< stop (checkpointed) once the run has made this many steps; 0: none
    long valEvery = 0;      ///< a val-loss record every this many steps too; 0: epoch ends only
    long logEvery = 20;     ///< a train-loss record (mean of those steps) every this many steps
    int valViewpoints = 0;  ///< a seeded subset of the val viewpoints; 0: all (or max_viewpoints)
    int valPoints = 200;    ///< N of a val viewpoint, whatever --points trains with (the paper's N)
    bool progress = true;   ///< a progress bar per epoch on stderr and a line per epoch on stdout
};

/// What run() did.
struct TrainingOutcome {
    bool stoppedAtMaxSteps = false;  ///< false: every asked-for epoch is done
};

class TrainingRun {
  public:
    /// `info` carries the configuration (info.training), encoder and provenance; `align`
    /// whether g is trained. Train clouds must not be empty and all clouds share one E (else
    /// DataError naming `out`'s data folder). `out` is the model file; its checkpoint and log are
    /// checkpointPath(out) and trainingLogPath(out).
    TrainingRun(std::vector<std::shared_ptr<const StoredFeatureCloud>> train,
                std::vector<std::shared_ptr<const StoredFeatureCloud>> val, FieldFileInfo info,
                bool align, std::filesystem::path out, TrainingRunOptions options = {});
    ~TrainingRun();

    /// Continues from a checkpoint of this configuration: weights, Adam and position; the log
    /// keeps only the records up to the checkpoint's step. Throws DataError naming the
    /// checkpoint when its embedding size or alignment differ from this run's.
    void resume(const LoadedCheckpoint& checkpoint);

    /// Trains until info.training.epochs epochs are done (or maxSteps). Throws
    /// std::runtime_error "training diverged ..." (naming the last good checkpoint) when a loss
    /// or a parameter is not finite; no model is written after that point.
    TrainingOutcome run();

    int dim() const;
    /// What the kernel runs: "fp32" or "bf16".
    std::string precision() const;
    size_t trainViewpoints() const;
    size_t valViewpoints() const;
    size_t tripletsPerEpoch() const;
    const TrainingPosition& position() const;

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace proreff
