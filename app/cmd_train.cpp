// proreff train: trains the field f (and the alignment network g) on the train split's feature
// clouds; a validation loss on the val split each epoch; an atomic checkpoint per epoch.
#include <fmt/core.h>
#include <malloc.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "app/commands.h"
#include "core/errors.h"
#include "core/features/feature_store.h"
#include "core/field/field_io.h"
#include "core/field/field_trainer.h"
#include "core/field/triplet_sampler.h"
#include "core/io/atomic_file.h"
#include "core/synthhouse/field_provenance.h"
#include "core/util/progress.h"
#include "core/world/data_folder.h"

namespace proreff::app {
namespace {

namespace fs = std::filesystem;
using Clouds = std::vector<std::shared_ptr<const StoredFeatureCloud>>;

struct TrainOptions {
    fs::path data, out;
    std::string encoder = "synth-dino";
    int epochs = 10;
    int points = 200;
    float lr = 1e-4f;
    bool noAlign = false;
    bool rotate = false, noRotate = false;
    float jitter = 0.02f;
    uint64_t seed = 0;
    bool resume = false;
    int threads = 2;
    int maxViewpoints = 0;
    int batchViewpoints = 1;
};

/// The run as configured: from the flags, or from the checkpoint when resuming.
struct RunConfig {
    TrainingConfig training;
    std::string encoder;
    bool align = true;
};

Clouds openClouds(const fs::path& data, const std::vector<std::string>& scans,
                  const std::string& encoder) {
    Clouds clouds;
    for (const auto& scan : scans) {
        const fs::path dir = featureDir(data, scan, encoder);
        if (!fs::exists(dir / "meta.json")) {
            throw DataError(dir.string(), "no " + encoder +
                                              " feature cloud (run `proreff extract "
                                              "--data " +
                                              data.string() + " --encoder " + encoder + "` first)");
        }
        clouds.push_back(std::make_shared<StoredFeatureCloud>(dir));
    }
    return clouds;
}

std::vector<std::string> splitScans(const DataFolder& folder, const std::string& split) {
    const auto it = folder.splits.find(split);
    return it == folder.splits.end() ? std::vector<std::string>{} : it->second;
}

bool allFinite(const std::vector<float>& v) {
    for (float x : v)
        if (!std::isfinite(x)) return false;
    return true;
}

/// A flag given on the command line that disagrees with the checkpoint.
template <class T>
void requireSame(const CLI::App& cmd, const char* flag, const T& given, const T& stored) {
    if (cmd.count(flag) && given != stored) {
        std::ostringstream s;
        s << "--resume: " << flag << " " << given << " differs from the checkpoint's " << stored
          << " (leave it out to continue with the checkpoint's)";
        throw UsageError(s.str());
    }
}

RunConfig configFromFlags(const TrainOptions& o, const DataFolder& folder) {
    RunConfig c;
    c.encoder = o.encoder;
    c.align = !o.noAlign;
    TrainingConfig& t = c.training;
    t.epochs = o.epochs;
    t.seed = o.seed;
    t.lr = o.lr;
    t.points = o.points;
    t.jitter = o.jitter;
    t.rotate = !o.noRotate;  // the paper augments base and aligned alike
    t.batchViewpoints = o.batchViewpoints;
    t.maxViewpoints = o.maxViewpoints;
    t.data = fs::absolute(o.data).lexically_normal().string();
    t.scans = splitScans(folder, "train");
    return c;
}

RunConfig configFromCheckpoint(const TrainOptions& o, const CLI::App& cmd,
                               const FieldFileInfo& info, const DataFolder& folder) {
    RunConfig c;
    c.training = info.training;
    c.training.epochs = o.epochs;
    c.encoder = info.encoder.empty() ? o.encoder : info.encoder;
    c.align = info.align;
    const TrainingConfig& t = info.training;
    requireSame(cmd, "--encoder", o.encoder, info.encoder);
    requireSame(cmd, "--seed", o.seed, t.seed);
    requireSame(cmd, "--lr", o.lr, t.lr);
    requireSame(cmd, "--points", o.points, t.points);
    requireSame(cmd, "--jitter", o.jitter, t.jitter);
    requireSame(cmd, "--max-viewpoints", o.maxViewpoints, t.maxViewpoints);
    requireSame(cmd, "--batch-viewpoints", o.batchViewpoints, t.batchViewpoints);
    if (cmd.count("--no-align") && info.align)
        throw UsageError("--resume: --no-align given but the checkpoint has an alignment network");
    if ((cmd.count("--rotate") && !t.rotate) || (cmd.count("--no-rotate") && t.rotate))
        throw UsageError("--resume: the rotation flag differs from the checkpoint's");
    if (splitScans(folder, "train") != t.scans) {
        throw UsageError("--resume: the train split of " + o.data.string() +
                         " differs from the scans the checkpoint was trained on");
    }
    return c;
}

/// Keeps the log lines of epochs <= `epoch` (a resumed run rewrites what follows).
void truncateLog(const fs::path& log, int epoch) {
    if (!fs::exists(log)) return;
    std::ifstream in(log);
    std::string kept, line;
    while (std::getline(in, line)) {
        try {
            const auto j = nlohmann::json::parse(line);
            if (j.value("epoch", 0) <= epoch) kept += line + "\n";
        } catch (const nlohmann::json::exception&) {
        }
    }
    AtomicFileWriter w(log, false);
    w.write(kept.data(), kept.size());
    w.commit();
}

void appendLog(const fs::path& log, const nlohmann::json& record) {
    std::ofstream out(log, std::ios::app);
    out << record.dump() << "\n";
    out.flush();
    if (!out) throw DataError(log.string(), "cannot append to the training log");
}

/// Mean loss over `selection` (weighted by triplets); `augment` as in training.
double validationLoss(FieldTrainer& trainer, const TripletSampler& sampler,
                      const std::vector<size_t>& selection, bool augment) {
    double sum = 0;
    size_t count = 0;
    for (size_t k : selection) {
        TripletBatch batch;
        sampler.addViewpoint(batch, k, -1, augment);
        const float loss = trainer.evaluate(batch);
        sum += double(loss) * batch.numTriplets();
        count += size_t(batch.numTriplets());
    }
    return count ? sum / double(count) : std::nan("");
}

[[noreturn]] void diverged(const std::string& what, int epoch, long step, const RunConfig& c,
                           const fs::path& out, int lastGood) {
    throw std::runtime_error(fmt::format(
        "training diverged: {} in epoch {} at step {} (lr {}); stopped without writing a model. "
        "{}",
        what, epoch + 1, step, c.training.lr,
        lastGood > 0
            ? fmt::format("{} keeps the last good checkpoint (epoch {})", out.string(), lastGood)
            : std::string("No checkpoint exists yet.")));
}

void run(const TrainOptions& o, const CLI::App& cmd) {
    mallopt(M_MMAP_THRESHOLD, 32 << 20);
    mallopt(M_TRIM_THRESHOLD, 1 << 30);
    mallopt(M_TOP_PAD, 256 << 20);
    const DataFolder folder = openDataFolder(o.data);
    const fs::path optimPath = optimizerStatePath(o.out), logPath = trainingLogPath(o.out);

    std::optional<LoadedField> checkpoint;
    RunConfig cfg;
    if (o.resume) {
        if (!fs::exists(o.out)) throw UsageError("--resume: no checkpoint at " + o.out.string());
        checkpoint.emplace(loadField(o.out));
        cfg = configFromCheckpoint(o, cmd, checkpoint->info, folder);
    } else {
        cfg = configFromFlags(o, folder);
    }
    const TrainingConfig& t = cfg.training;
    if (t.scans.empty())
        throw DataError(splitListPath(o.data, "train").string(), "no train scans listed");

    const Clouds trainClouds = openClouds(o.data, t.scans, cfg.encoder);
    const std::vector<std::string> valScans = splitScans(folder, "val");
    const Clouds valClouds = openClouds(o.data, valScans, cfg.encoder);
    TripletSamplerOptions so;
    so.points = t.points;
    so.jitter = t.jitter;
    so.rotate = t.rotate;
    so.seed = t.seed;
    const TripletSampler trainSampler(trainClouds, so);
    const TripletSampler valSampler(valClouds, so);
    const int dim = trainSampler.dim();
    if (!valClouds.empty() && valSampler.dim() != dim) {
        throw DataError(valScans.front(),
                        "val feature clouds have E=" + std::to_string(valSampler.dim()) +
                            " but the train clouds E=" + std::to_string(dim));
    }
    const std::vector<size_t> trainSel = trainSampler.subset(t.maxViewpoints, 1);
    const std::vector<size_t> valSel = valSampler.subset(t.maxViewpoints, 2);
    if (trainSel.empty()) throw DataError(o.data.string(), "the train split has no feature points");

    FieldModel field(dim, uint32_t(t.seed * 2 + 1));
    std::optional<AlignModel> align;
    if (cfg.align) align.emplace(dim, uint32_t(t.seed * 2 + 2));
    TrainerOptions topt;
    topt.adam.lr = t.lr;
    topt.threads = o.threads;
    int startEpoch = 0;
    long step = 0;
    if (checkpoint) {
        if (checkpoint->field.embeddingDim() != dim) {
            throw DataError(o.out.string(), "the model's embedding size is E=" +
                                                std::to_string(checkpoint->field.embeddingDim()) +
                                                " but the " + cfg.encoder +
                                                " clouds give E=" + std::to_string(dim));
        }
        field.parameters() = checkpoint->field.parameters();
        if (align) align->parameters() = checkpoint->align->parameters();
        startEpoch = checkpoint->info.epoch;
        step = checkpoint->info.step;
    }
    FieldTrainer trainer(field, align ? &*align : nullptr, topt);
    FieldTrainer worldEval(field, nullptr, topt);
    if (checkpoint) {
        const int optimEpoch = loadOptimizerState(optimPath, field, align ? &*align : nullptr,
                                                  trainer.fieldOptimizer(),
                                                  align ? &trainer.alignOptimizer() : nullptr);
        if (optimEpoch != startEpoch) {
            throw DataError(optimPath.string(), fmt::format("optimiser state is from epoch {} but "
                                                            "the model from epoch {}",
                                                            optimEpoch, startEpoch));
        }
        truncateLog(logPath, startEpoch);
        fmt::print("resuming {} at epoch {} (step {})\n", o.out.string(), startEpoch, step);
    } else {
        std::error_code ec;
        fs::remove(logPath, ec);
    }
    if (startEpoch >= t.epochs) {
        fmt::print("{} already has {} epochs; nothing to do (raise --epochs)\n", o.out.string(),
                   startEpoch);
        return;
    }
    size_t epochTriplets = 0;
    for (size_t k : trainSel) epochTriplets += trainSampler.tripletCount(k);
    fmt::print(
        "train: {} on {} train viewpoints ({} scans), {} val viewpoints; E={}, N={}, {} "
        "triplets/epoch, align {}, rotate {}, jitter {} m, lr {}, {} threads\n",
        cfg.encoder, trainSel.size(), t.scans.size(), valSel.size(), dim, t.points, epochTriplets,
        cfg.align ? "on" : "off", t.rotate ? "on" : "off", t.jitter, t.lr, trainer.threads());
    std::fflush(stdout);

    FieldFileInfo info;
    info.encoder = trainClouds.front()->meta().encoder;
    info.training = t;
    stampFieldProvenance(info, o.data);
    int lastGood = startEpoch;
    for (int epoch = startEpoch; epoch < t.epochs; ++epoch) {
        const auto t0 = std::chrono::steady_clock::now();
        const std::vector<size_t> order = trainSampler.epochOrder(trainSel, epoch);
        ProgressBar bar(fmt::format("epoch {}/{}", epoch + 1, t.epochs), epochTriplets, "triplets");
        double lossSum = 0;
        size_t lossCount = 0;
        for (size_t b = 0; b < order.size(); b += size_t(t.batchViewpoints)) {
            TripletBatch batch;
            for (size_t k = b; k < std::min(order.size(), b + size_t(t.batchViewpoints)); ++k)
                trainSampler.addViewpoint(batch, order[k], epoch);
            const float loss = trainer.step(batch);
            ++step;
            if (!std::isfinite(loss))
                diverged(fmt::format("loss {}", loss), epoch, step, cfg, o.out, lastGood);
            lossSum += double(loss) * batch.numTriplets();
            lossCount += size_t(batch.numTriplets());
            bar.advance(size_t(batch.numTriplets()),
                        fmt::format("loss {:.4f}", lossSum / double(lossCount)));
        }
        bar.finish();
        const double trainSeconds = bar.elapsedSeconds();
        if (!allFinite(field.parameters()) || (align && !allFinite(align->parameters())))
            diverged("parameters became NaN or inf", epoch, step, cfg, o.out, lastGood);
        const double trainLoss = lossSum / double(lossCount);
        const double valLoss = validationLoss(trainer, valSampler, valSel, true);
        const double valWorld = validationLoss(worldEval, valSampler, valSel, false);
        if (!valSel.empty() && !std::isfinite(valLoss))
            diverged("validation loss is not finite", epoch, step, cfg, o.out, lastGood);

        info.epoch = epoch + 1;
        info.step = step;
        saveOptimizerState(optimPath, field, align ? &*align : nullptr, trainer.fieldOptimizer(),
                           align ? &trainer.alignOptimizer() : nullptr, info.epoch, step);
        saveField(o.out, field, align ? &*align : nullptr, info);
        lastGood = info.epoch;
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        nlohmann::json record{{"epoch", info.epoch},
                              {"step", step},
                              {"train_loss", trainLoss},
                              {"seconds", seconds},
                              {"train_seconds", trainSeconds},
                              {"triplets_per_s", double(epochTriplets) / trainSeconds}};
        record["val_loss"] = valSel.empty() ? nlohmann::json() : nlohmann::json(valLoss);
        record["val_loss_world"] = valSel.empty() ? nlohmann::json() : nlohmann::json(valWorld);
        appendLog(logPath, record);
        fmt::print(
            "epoch {}/{}: train loss {:.5f}, val loss {:.5f} (field alone, world frame "
            "{:.5f}), {:.0f} triplets/s, {:.1f} s; checkpoint {}\n",
            info.epoch, t.epochs, trainLoss, valLoss, valWorld,
            double(epochTriplets) / trainSeconds, seconds, o.out.string());
        std::fflush(stdout);
    }
}

void setup(CLI::App& root) {
    auto o = std::make_shared<TrainOptions>();
    auto* cmd = root.add_subcommand("train", "Train the field (+ alignment network)");
    cmd->add_option("--data", o->data, "Data folder with extracted feature clouds")->required();
    cmd->add_option("--out", o->out, "Model file (.safetensors); rewritten at every epoch end")
        ->required();
    cmd->add_option("--encoder", o->encoder, "Feature clouds to train on (default synth-dino)");
    cmd->add_option("--epochs", o->epochs, "Epochs (each train viewpoint once; default 10)")
        ->check(CLI::PositiveNumber);
    cmd->add_option("--points", o->points, "Points sampled per viewpoint, N (default 200)")
        ->check(CLI::PositiveNumber);
    cmd->add_option("--lr", o->lr, "Adam learning rate (default 1e-4)")->check(CLI::PositiveNumber);
    cmd->add_flag("--no-align", o->noAlign, "Train the base model (no alignment network)");
    auto* rot = cmd->add_flag("--rotate", o->rotate,
                              "Random rotation per viewpoint (the default, for base and aligned)");
    cmd->add_flag("--no-rotate", o->noRotate, "No random rotation per viewpoint")->excludes(rot);
    cmd->add_option("--jitter", o->jitter, "Sigma of the perturbation of v, metres (default 0.02)")
        ->check(CLI::NonNegativeNumber);
    cmd->add_option("--seed", o->seed, "Seed (sampling, shuffling, initialisation; default 0)");
    cmd->add_flag("--resume", o->resume, "Continue from the checkpoint at --out");
    cmd->add_option("--threads", o->threads, "Threads (default 2; 0: OpenMP default)");
    cmd->add_option("--max-viewpoints", o->maxViewpoints,
                    "Use at most K train and K val viewpoints (a seeded choice; 0: all)")
        ->check(CLI::NonNegativeNumber);
    cmd->add_option("--batch-viewpoints", o->batchViewpoints,
                    "Whole viewpoints per optimiser step (default 1: N^2 triplets)")
        ->check(CLI::PositiveNumber);
    cmd->callback([o, cmd] { run(*o, *cmd); });
}

}  // namespace
PROREFF_VERB(train, setup);
}  // namespace proreff::app
