// proreff train: the options of a training run (core/field/training_run.h), checked against the
// checkpoint when resuming.
#include <fmt/core.h>
#include <malloc.h>

#include <filesystem>
#include <memory>
#include <optional>
#include <sstream>

#include "app/commands.h"
#include "app/option_checks.h"
#include "core/errors.h"
#include "core/features/cloud_fingerprint.h"
#include "core/features/encoder_role.h"
#include "core/features/feature_store.h"
#include "core/field/field_io.h"
#include "core/field/training_run.h"
#include "core/io/file_lock.h"
#include "core/io/output_policy.h"
#include "core/synthhouse/field_provenance.h"
#include "core/world/data_folder.h"

namespace proreff::app {
namespace {

namespace fs = std::filesystem;
using Clouds = std::vector<std::shared_ptr<const StoredFeatureCloud>>;

struct TrainOptions {
    fs::path data, out;
    std::string encoder = kDinoRole;
    int epochs = 10;
    int points = 200;
    float lr = 1e-3f;  // the README's training study (lowest val loss per triplet)
    bool noAlign = false;
    bool rotate = false, noRotate = false;
    float jitter = 0.02f;
    uint64_t seed = 0;
    bool resume = false;
    int threads = 2;
    std::string precision = "auto";
    int maxViewpoints = 0;
    int batchViewpoints = 1;
    double checkpointMinutes = 5;
    long maxSteps = 0;
    long valEvery = 0;
    long logEvery = 20;
    int valViewpoints = 0;
    int valPoints = 200;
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
    c.encoder = info.encoderRole.empty() ? o.encoder : info.encoderRole;
    c.align = info.align;
    const TrainingConfig& t = info.training;
    requireSame(cmd, "--encoder", o.encoder, info.encoderRole);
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

void run(const TrainOptions& o, const CLI::App& cmd) {
    mallopt(M_MMAP_THRESHOLD, 32 << 20);
    mallopt(M_TRIM_THRESHOLD, 1 << 30);
    mallopt(M_TOP_PAD, 256 << 20);
    if (fs::is_directory(o.out))
        throw UsageError("--out " + o.out.string() + " is a folder; give a model file name");
    declareInputTree(o.data, "the data folder");
    claimOutput(o.out, "--out");
    claimOutput(checkpointPath(o.out), "--out (its checkpoint)");
    claimOutput(trainingLogPath(o.out), "--out (its training log)");
    // One run per model: two at once would interleave their checkpoints and logs.
    const FileLock lock(o.out.string() + ".lock", o.out.string(), "another proreff train");
    const DataFolder folder = openDataFolder(o.data);
    const fs::path ckptPath = checkpointPath(o.out);

    std::optional<LoadedCheckpoint> checkpoint;
    RunConfig cfg;
    if (o.resume) {
        if (!fs::exists(ckptPath)) {
            throw UsageError("--resume: no checkpoint at " + ckptPath.string() +
                             (fs::exists(o.out) ? " (" + o.out.string() +
                                                      " alone cannot resume: it holds no "
                                                      "optimiser state)"
                                                : std::string()));
        }
        checkpoint.emplace(loadCheckpoint(ckptPath));
        cfg = configFromCheckpoint(o, cmd, checkpoint->model.info, folder);
    } else {
        cfg = configFromFlags(o, folder);
    }
    const TrainingConfig& t = cfg.training;
    if (t.scans.empty())
        throw DataError(splitListPath(o.data, "train").string(), "no train scans listed");

    FieldFileInfo info;
    info.training = t;
    const Clouds trainClouds = openClouds(o.data, t.scans, cfg.encoder);
    info.encoder = trainClouds.front()->meta().encoder;
    info.encoderRole = cfg.encoder;
    stampFieldProvenance(info, o.data);
    if (info.encoderFingerprint.empty())  // real data: the encoder's own fingerprint
        info.encoderFingerprint = trainClouds.front()->meta().encoderFingerprint;
    std::vector<std::string> trainedOn = t.scans;
    for (const std::string& s : splitScans(folder, "val")) trainedOn.push_back(s);
    info.cloudFingerprint = cloudsFingerprint(o.data, trainedOn, cfg.encoder);
    if (checkpoint && !checkpoint->model.info.cloudFingerprint.empty() &&
        checkpoint->model.info.cloudFingerprint != info.cloudFingerprint)
        throw UsageError(fmt::format(
            "--resume: {} was trained on other feature clouds (fingerprint {}; {}'s {} clouds "
            "now give {}: re-extracted, or another data folder); train afresh without --resume",
            ckptPath.string(), checkpoint->model.info.cloudFingerprint, o.data.string(),
            cfg.encoder, info.cloudFingerprint));
    TrainingRunOptions ro;
    ro.threads = o.threads;
    ro.precision = o.precision;
    ro.checkpointSeconds = o.checkpointMinutes * 60.0;
    ro.maxSteps = o.maxSteps;
    ro.valEvery = o.valEvery;
    ro.logEvery = o.logEvery;
    ro.valViewpoints = o.valViewpoints;
    ro.valPoints = o.valPoints;
    TrainingRun trainingRun(trainClouds, openClouds(o.data, splitScans(folder, "val"), cfg.encoder),
                            info, cfg.align, o.out, ro);
    if (checkpoint) {
        trainingRun.resume(*checkpoint);
        const TrainingPosition& p = trainingRun.position();
        fmt::print("resuming {} in epoch {} at step {} ({} of its batches done)\n", o.out.string(),
                   p.epoch + 1, p.step, p.batch);
    }
    if (trainingRun.position().epoch >= t.epochs) {
        fmt::print("{} already has {} epochs; nothing to do (raise --epochs)\n", o.out.string(),
                   trainingRun.position().epoch);
        return;
    }
    fmt::print(
        "train: {} on {} train viewpoints ({} scans), {} val viewpoints; E={}, N={}, {} "
        "triplets/epoch, {} viewpoint(s) a step, align {}, rotate {}, jitter {} m, lr {}, {} "
        "threads, {} products; checkpoint every {} min\n",
        cfg.encoder, trainingRun.trainViewpoints(), t.scans.size(), trainingRun.valViewpoints(),
        trainingRun.dim(), t.points, trainingRun.tripletsPerEpoch(), t.batchViewpoints,
        cfg.align ? "on" : "off", t.rotate ? "on" : "off", t.jitter, t.lr, o.threads,
        trainingRun.precision(), o.checkpointMinutes);
    std::fflush(stdout);
    const TrainingOutcome done = trainingRun.run();
    if (done.stoppedAtMaxSteps) {
        fmt::print(
            "stopped at step {} (--max-steps) in epoch {}; checkpoint {} (continue with "
            "--resume)\n",
            trainingRun.position().step, trainingRun.position().epoch + 1, ckptPath.string());
    }
}

void setup(CLI::App& root) {
    auto o = std::make_shared<TrainOptions>();
    auto* cmd = root.add_subcommand("train", "Train the field (+ alignment network)");
    cmd->add_option("--data", o->data, "Data folder with extracted feature clouds")->required();
    cmd->add_option("--out", o->out,
                    "Model file (.safetensors); rewritten at every checkpoint, beside M.ckpt."
                    "safetensors (what --resume reads) and the log M.log.jsonl")
        ->required();
    addCloudChoice(*cmd, "--encoder", o->encoder,
                   "Feature clouds to train on, by role (default dino)");
    addInt(*cmd, "--epochs", o->epochs, 1, 1000000,
           "Epochs (each train viewpoint once; default 10)");
    addInt(*cmd, "--points", o->points, 2, 1000000,
           "Points sampled per viewpoint, N (default 200)");
    // Up to 1e30: a rate that diverges is stopped by the run, naming it (tests/app train_test).
    addReal(*cmd, "--lr", o->lr, 0, 1e30, true, false,
            "Adam learning rate (default 1e-3, the README's training study)");
    cmd->add_flag("--no-align", o->noAlign, "Train the base model (no alignment network)");
    auto* rot = cmd->add_flag("--rotate", o->rotate,
                              "Random rotation per viewpoint (the default, for base and aligned)");
    cmd->add_flag("--no-rotate", o->noRotate, "No random rotation per viewpoint")->excludes(rot);
    addReal(*cmd, "--jitter", o->jitter, 0, 10, false, false,
            "Sigma of the perturbation of v, metres (default 0.02)");
    addSeed(*cmd, "--seed", o->seed, "Seed (sampling, shuffling, initialisation; default 0)");
    cmd->add_flag("--resume", o->resume, "Continue from the checkpoint at --out");
    addInt(*cmd, "--threads", o->threads, 0, kMaxThreads, "Threads (default 2; 0: OpenMP default)");
    addChoice(*cmd, "--precision", o->precision, {"auto", "fp32", "bf16"},
              "The hidden layers' products: auto (bf16 where the CPU has AVX512-BF16, else "
              "fp32), fp32, or bf16 (refused where the CPU lacks it)")
        ->capture_default_str();
    addInt(*cmd, "--max-viewpoints", o->maxViewpoints, 0, kMaxCount,
           "Use at most K train and K val viewpoints (a seeded choice; 0: all)");
    addInt(*cmd, "--batch-viewpoints", o->batchViewpoints, 1, 100000,
           "Whole viewpoints per optimiser step (default 1: N^2 triplets)");
    addReal(*cmd, "--checkpoint-minutes", o->checkpointMinutes, 0, 1e6, false, false,
            "Checkpoint at least this often, besides every epoch end (default 5; 0: "
            "after every step)");
    addInt(*cmd, "--max-steps", o->maxSteps, 0, 1000000000000LL,
           "Stop with a checkpoint once the run has made this many optimiser steps in "
           "all (0: no limit; --resume continues)");
    addInt(*cmd, "--val-every", o->valEvery, 0, 1000000000000LL,
           "A validation loss every this many steps besides epoch ends (0: epoch ends)");
    addInt(*cmd, "--log-every", o->logEvery, 1, 1000000000000LL,
           "A train-loss log record every this many steps (default 20)");
    addInt(*cmd, "--val-viewpoints", o->valViewpoints, 0, kMaxCount,
           "Validate on a seeded subset of this many val viewpoints (0: all)");
    addInt(*cmd, "--val-points", o->valPoints, 2, 1000000,
           "Points N of a val viewpoint, whatever --points is, so runs of any N compare "
           "(default 200, the paper's N)");
    cmd->callback([o, cmd] { run(*o, *cmd); });
}

}  // namespace
PROREFF_VERB(train, setup);
}  // namespace proreff::app
