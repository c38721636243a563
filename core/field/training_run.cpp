#include "core/field/training_run.h"

#include <fmt/core.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <random>

#include "core/errors.h"
#include "core/field/field_trainer.h"
#include "core/field/training_log.h"
#include "core/field/triplet_sampler.h"
#include "core/util/progress.h"

namespace proreff {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using Clouds = std::vector<std::shared_ptr<const StoredFeatureCloud>>;

bool allFinite(const std::vector<float>& v) {
    for (float x : v)
        if (!std::isfinite(x)) return false;
    return true;
}

nlohmann::json orNull(const std::vector<size_t>& sel, double v) {
    return sel.empty() ? nlohmann::json() : nlohmann::json(v);
}

void copyAdam(const Adam& from, Adam& to) {
    to.firstMoment() = from.firstMoment();
    to.secondMoment() = from.secondMoment();
    to.setStepCount(from.stepCount());
}

}  // namespace

struct TrainingRun::Impl {
    Impl(Clouds train, Clouds val, FieldFileInfo i, bool withAlign, fs::path o,
         TrainingRunOptions opt)
        : info(std::move(i)),
          out(std::move(o)),
          options(opt),
          trainSampler(std::move(train), samplerOptions(info.training)),
          valSampler(std::move(val), samplerOptions(info.training, opt.valPoints)),
          field(trainSampler.dim(), uint32_t(info.training.seed * 2 + 1)) {
        const TrainingConfig& t = info.training;
        if (withAlign) align.emplace(field.embeddingDim(), uint32_t(t.seed * 2 + 2));
        if (!valSampler.viewpoints().empty() && valSampler.dim() != trainSampler.dim()) {
            throw DataError(t.data, fmt::format("val feature clouds have E={} but the train clouds "
                                                "E={}",
                                                valSampler.dim(), trainSampler.dim()));
        }
        trainSel = trainSampler.subset(t.maxViewpoints, 1);
        int valCount = t.maxViewpoints;
        if (options.valViewpoints > 0)
            valCount =
                valCount > 0 ? std::min(valCount, options.valViewpoints) : options.valViewpoints;
        valSel = valSampler.subset(valCount, 2);
        if (trainSel.empty()) throw DataError(t.data, "the train split has no feature points");
        for (size_t k : trainSel) epochTriplets += trainSampler.tripletCount(k);
        TrainerOptions topt;
        topt.adam.lr = t.lr;
        topt.threads = options.threads;
        topt.precision = options.precision;
        trainer = std::make_unique<FieldTrainer>(field, align ? &*align : nullptr, topt);
        worldEval = std::make_unique<FieldTrainer>(field, nullptr, topt);
    }

    static TripletSamplerOptions samplerOptions(const TrainingConfig& t, int points = 0) {
        TripletSamplerOptions so;
        so.points = points > 0 ? points : t.points;
        so.jitter = t.jitter;
        so.rotate = t.rotate;
        so.seed = t.seed;
        return so;
    }

    /// Mean loss over the val selection (weighted by triplets); `augment` as in training. With
    /// `shuffled`, also (second) the loss on the same batches with each viewpoint's queries
    /// permuted (TripletBatch::permuteQueries, seeded); else the second is NaN.
    std::pair<double, double> validationLoss(FieldTrainer& t, bool augment, bool shuffled) const {
        double sum = 0, sumShuffled = 0;
        size_t count = 0;
        for (size_t k : valSel) {
            TripletBatch batch;
            valSampler.addViewpoint(batch, k, -1, augment);
            const double n = batch.numTriplets();
            sum += double(t.evaluate(batch)) * n;
            if (shuffled) {
                std::mt19937_64 rng(info.training.seed * 0x9e3779b97f4a7c15ull + k);
                batch.permuteQueries(rng);
                sumShuffled += double(t.evaluate(batch)) * n;
            }
            count += size_t(n);
        }
        const double nan = std::nan("");
        if (count == 0) return {nan, nan};
        return {sum / double(count), shuffled ? sumShuffled / double(count) : nan};
    }

    [[noreturn]] void diverged(const std::string& what) const {
        throw std::runtime_error(fmt::format(
            "training diverged: {} in epoch {} at step {} (lr {}); stopped without writing a "
            "model. {}",
            what, position.epoch + 1, position.step, info.training.lr,
            lastGoodStep >= 0 ? fmt::format("{} keeps the last good checkpoint (step {})",
                                            out.string(), lastGoodStep)
                              : std::string("No checkpoint exists yet.")));
    }

    /// The checkpoint first (all a resume needs), then the model file.
    void checkpoint() {
        if (!allFinite(field.parameters()) || (align && !allFinite(align->parameters())))
            diverged("parameters became NaN or inf");
        info.step = position.step;
        info.epoch = position.epoch;
        saveCheckpoint(checkpointPath(out), field, align ? &*align : nullptr, info,
                       trainer->fieldOptimizer(), align ? &trainer->alignOptimizer() : nullptr,
                       position);
        saveField(out, field, align ? &*align : nullptr, info);
        lastGoodStep = position.step;
        lastCheckpoint = Clock::now();
    }

    void validationRecord() {
        const auto [val, shuffled] = validationLoss(*trainer, true, true);
        const double world = validationLoss(*worldEval, false, false).first;
        if (!valSel.empty() && !std::isfinite(val)) diverged("validation loss is not finite");
        lastVal = val;
        lastValWorld = world;
        lastValShuffled = shuffled;
        log({{"kind", "val"},
             {"step", position.step},
             {"epoch", epochFraction()},
             {"triplets", double(position.step) * tripletsPerStep()},
             {"val_loss", orNull(valSel, val)},
             {"val_loss_world", orNull(valSel, world)},
             {"val_loss_shuffled", orNull(valSel, shuffled)}});
    }

    /// Index into the epoch order of batch b's first viewpoint.
    size_t batchStart(long b) const { return size_t(b) * size_t(info.training.batchViewpoints); }
    double epochFraction() const { return position.epoch + double(position.batch) / batches(); }
    long batches() const {
        const long b = long(info.training.batchViewpoints);
        return (long(trainSel.size()) + b - 1) / b;
    }
    double tripletsPerStep() const { return double(epochTriplets) / double(batches()); }
    fs::path logPath() const { return trainingLogPath(out); }
    /// A fresh run's first record replaces the previous run's log in one atomic write (a full
    /// disk keeps the old log whole); later records append.
    void log(const nlohmann::json& record) {
        if (replaceLog) {
            replaceTrainingLog(logPath(), record);
            replaceLog = false;
        } else {
            appendTrainingLog(logPath(), record);
        }
    }

    TrainingOutcome run() {
        const TrainingConfig& t = info.training;
        TrainingOutcome outcome;
        lastCheckpoint = Clock::now();
        replaceLog = position.step == 0 && position.batch == 0 && position.epoch == 0;
        while (position.epoch < t.epochs) {
            const std::vector<size_t> order = trainSampler.epochOrder(trainSel, position.epoch);
            std::optional<ProgressBar> bar;
            if (options.progress) {
                bar.emplace(fmt::format("epoch {}/{}", position.epoch + 1, t.epochs), epochTriplets,
                            "triplets");
                size_t done = 0;
                for (size_t k = 0; k < std::min(order.size(), batchStart(position.batch)); ++k)
                    done += trainSampler.tripletCount(order[k]);
                bar->advance(done);
            }
            while (position.batch < batches()) {
                if (options.maxSteps > 0 && position.step >= options.maxSteps) {
                    checkpoint();
                    outcome.stoppedAtMaxSteps = true;
                    return outcome;
                }
                const auto s0 = Clock::now();
                TripletBatch batch;
                const size_t first = batchStart(position.batch);
                for (size_t k = first; k < std::min(order.size(), batchStart(position.batch + 1));
                     ++k)
                    trainSampler.addViewpoint(batch, order[k], position.epoch);
                const float loss = trainer->step(batch);
                ++position.step;
                ++position.batch;
                if (!std::isfinite(loss)) diverged(fmt::format("loss {}", loss));
                const double n = batch.numTriplets();
                position.lossSum += double(loss) * n;
                position.lossCount += n;
                position.windowSum += double(loss) * n;
                position.windowCount += n;
                position.trainSeconds += std::chrono::duration<double>(Clock::now() - s0).count();
                if (position.step % options.logEvery == 0) {
                    log({{"kind", "train"},
                         {"step", position.step},
                         {"epoch", epochFraction()},
                         {"triplets", double(position.step) * tripletsPerStep()},
                         {"train_loss", position.windowSum / position.windowCount}});
                    position.windowSum = position.windowCount = 0;
                }
                if (bar)
                    bar->advance(size_t(n),
                                 fmt::format("loss {:.4f}", position.lossSum / position.lossCount));
                if (position.batch == batches()) break;
                if (options.valEvery > 0 && position.step % options.valEvery == 0)
                    validationRecord();
                if (std::chrono::duration<double>(Clock::now() - lastCheckpoint).count() >=
                    options.checkpointSeconds)
                    checkpoint();
            }
            if (bar) bar->finish();
            endEpoch();
        }
        return outcome;
    }

    void endEpoch() {
        if (!allFinite(field.parameters()) || (align && !allFinite(align->parameters())))
            diverged("parameters became NaN or inf");
        validationRecord();
        const double trainLoss = position.lossSum / position.lossCount;
        const double trainSeconds = position.trainSeconds;
        log({{"kind", "epoch"},
             {"epoch", position.epoch + 1},
             {"step", position.step},
             {"triplets", double(position.step) * tripletsPerStep()},
             {"train_loss", trainLoss},
             {"train_seconds", trainSeconds},
             {"triplets_per_s", double(epochTriplets) / trainSeconds},
             {"val_loss", orNull(valSel, lastVal)},
             {"val_loss_world", orNull(valSel, lastValWorld)},
             {"val_loss_shuffled", orNull(valSel, lastValShuffled)}});
        ++position.epoch;
        position.batch = 0;
        position.lossSum = position.lossCount = position.trainSeconds = 0;
        checkpoint();
        if (options.progress) {
            fmt::print(
                "epoch {}/{}: train loss {:.5f}, val loss {:.5f} (queries shuffled {:.5f}; field "
                "alone, world frame {:.5f}), {:.0f} triplets/s; checkpoint {}\n",
                position.epoch, info.training.epochs, trainLoss, lastVal, lastValShuffled,
                lastValWorld, double(epochTriplets) / trainSeconds, out.string());
            std::fflush(stdout);
        }
    }

    FieldFileInfo info;
    fs::path out;
    TrainingRunOptions options;
    TripletSampler trainSampler, valSampler;
    FieldModel field;
    std::optional<AlignModel> align;
    std::vector<size_t> trainSel, valSel;
    size_t epochTriplets = 0;
    std::unique_ptr<FieldTrainer> trainer, worldEval;
    TrainingPosition position;
    long lastGoodStep = -1;
    bool replaceLog = false;
    double lastVal = std::nan(""), lastValWorld = std::nan(""), lastValShuffled = std::nan("");
    Clock::time_point lastCheckpoint;
};

TrainingRun::TrainingRun(Clouds train, Clouds val, FieldFileInfo info, bool align, fs::path out,
                         TrainingRunOptions options)
    : impl_(std::make_unique<Impl>(std::move(train), std::move(val), std::move(info), align,
                                   std::move(out), options)) {}

TrainingRun::~TrainingRun() = default;

void TrainingRun::resume(const LoadedCheckpoint& c) {
    Impl& m = *impl_;
    const std::string source = checkpointPath(m.out).string();
    if (c.model.field.embeddingDim() != m.field.embeddingDim()) {
        throw DataError(source, fmt::format("the model's embedding size is E={} but the feature "
                                            "clouds give E={}",
                                            c.model.field.embeddingDim(), m.field.embeddingDim()));
    }
    if (c.model.align.has_value() != m.align.has_value())
        throw DataError(source, c.model.align ? "holds an alignment network but the run has none"
                                              : "holds no alignment network but the run has one");
    m.field.parameters() = c.model.field.parameters();
    copyAdam(c.fieldAdam, m.trainer->fieldOptimizer());
    if (m.align) {
        m.align->parameters() = c.model.align->parameters();
        copyAdam(c.alignAdam, m.trainer->alignOptimizer());
    }
    m.position = c.position;
    m.lastGoodStep = c.position.step;
    truncateTrainingLog(m.logPath(), c.position.step);
}

TrainingOutcome TrainingRun::run() {
    return impl_->run();
}

int TrainingRun::dim() const {
    return impl_->field.embeddingDim();
}
std::string TrainingRun::precision() const {
    return impl_->trainer->precision();
}
size_t TrainingRun::trainViewpoints() const {
    return impl_->trainSel.size();
}
size_t TrainingRun::valViewpoints() const {
    return impl_->valSel.size();
}
size_t TrainingRun::tripletsPerEpoch() const {
    return impl_->epochTriplets;
}
const TrainingPosition& TrainingRun::position() const {
    return impl_->position;
}

}  // namespace proreff
