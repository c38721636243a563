// proreff train and proreff query on the tiny world (--grid 8): the loss falls, --resume equals
// an uninterrupted run, divergence writes no model, query writes arrays of the right shape, and
// bad files are named.
#include <gtest/gtest.h>

#include <random>

#include <chrono>

#include <tuple>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include <opencv2/imgcodecs.hpp>
#include "core/field/field_io.h"
#include "core/io/npy.h"
#include "run_cli.h"

using namespace proreff;
using namespace proreff::test;
namespace fs = std::filesystem;

namespace {

class TrainCli : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        dir_ = new TempDir("train");
        data_ = dir_->path / "data";
        makeTinyWorld(data_, dir_->path, "--encoder synth-dino");
        if (HasFatalFailure()) return;
    }
    static void TearDownTestSuite() { delete dir_; }

    /// `proreff train` on the tiny world with small, fast settings plus `extra` (learning rate
    /// `lr`).
    static CliResult train(const fs::path& out, const std::string& extra,
                           const std::string& lr = "1e-3") {
        return runCli("train --data " + quoted(data_) + " --val-points 24 --out " + quoted(out) +
                          " --points 24 --max-viewpoints 6 --seed 3 --threads 2 --lr " + lr + " " +
                          extra,
                      dir_->path);
    }

    /// The log's records of one kind ("epoch", "train" or "val"; empty: all).
    static std::vector<nlohmann::json> readLog(const fs::path& model,
                                               const std::string& kind = "epoch") {
        std::vector<nlohmann::json> lines;
        std::istringstream in(slurpFile(trainingLogPath(model)));
        std::string line;
        while (std::getline(in, line)) {
            auto j = nlohmann::json::parse(line);
            if (kind.empty() || j.at("kind") == kind) lines.push_back(std::move(j));
        }
        return lines;
    }

    /// The log without its timing fields.
    static std::vector<nlohmann::json> untimedLog(const fs::path& model) {
        auto lines = readLog(model, "");
        for (auto& l : lines) {
            l.erase("train_seconds");
            l.erase("triplets_per_s");
        }
        return lines;
    }

    static TempDir* dir_;
    static fs::path data_;
};

TempDir* TrainCli::dir_ = nullptr;
fs::path TrainCli::data_;

}  // namespace

TEST_F(TrainCli, TwoEpochsLowerTheLossAndWriteACheckpoint) {
    const fs::path model = dir_->path / "two.safetensors";
    const CliResult r = train(model, "--epochs 2 --log-every 2");
    ASSERT_EQ(r.exitCode, 0) << r.err << r.out;
    EXPECT_NE(r.out.find("epoch 2/2"), std::string::npos) << r.out;
    const auto log = readLog(model);
    ASSERT_EQ(log.size(), 2u);
    for (const auto& l : log) {
        EXPECT_TRUE(std::isfinite(l.at("val_loss").get<double>()));
        EXPECT_TRUE(std::isfinite(l.at("val_loss_world").get<double>()));
        EXPECT_TRUE(std::isfinite(l.at("val_loss_shuffled").get<double>()));
        EXPECT_NE(l.at("val_loss_shuffled").get<double>(), l.at("val_loss").get<double>());
        EXPECT_GT(l.at("train_seconds").get<double>(), 0.0);
    }
    EXPECT_LT(log[1].at("train_loss").get<double>(), log[0].at("train_loss").get<double>());
    EXPECT_LT(log[1].at("val_loss").get<double>(), log[0].at("val_loss").get<double>());
    const LoadedField f = loadField(model, 768);
    EXPECT_TRUE(f.align.has_value());
    EXPECT_EQ(f.info.epoch, 2);
    EXPECT_EQ(f.info.encoder, "synth-dino");
    EXPECT_EQ(f.info.training.seed, 3u);
    EXPECT_EQ(f.info.training.points, 24);
    EXPECT_TRUE(f.info.training.rotate);
    EXPECT_FALSE(f.info.training.scans.empty());
    EXPECT_TRUE(fs::exists(checkpointPath(model)));
    EXPECT_EQ(readLog(model, "train").size(), 6u);  // 12 steps, a record every 2
    EXPECT_EQ(readLog(model, "val").size(), 2u);
    // The loss curves of this log (and a log that is not one is named).
    const fs::path figs = dir_->path / "loss_figs";
    const CliResult fig = runCli(
        "figures --loss " + quoted(trainingLogPath(model)) + " --out " + quoted(figs), dir_->path);
    ASSERT_EQ(fig.exitCode, 0) << fig.err;
    const cv::Mat png = cv::imread((figs / "loss_curves.png").string());
    EXPECT_EQ(png.cols, 720 * 2 + 300);
    EXPECT_EQ(png.rows, 520);
    const std::string table = slurpFile(figs / "loss_curves.md");
    EXPECT_NE(table.find("| two |"), std::string::npos) << table;  // named after the model
    EXPECT_NE(table.find("val loss at"), std::string::npos) << table;
    EXPECT_NE(table.find("query gain"), std::string::npos) << table;
    const CliResult bad =
        runCli("figures --loss " + quoted(model) + " --out " + quoted(figs), dir_->path);
    EXPECT_EQ(bad.exitCode, 1);
    EXPECT_NE(bad.err.find(model.string()), std::string::npos) << bad.err;
    for (const auto& e : fs::directory_iterator(dir_->path))
        EXPECT_EQ(e.path().string().find(".tmp-"), std::string::npos) << e.path();
}

TEST_F(TrainCli, ResumeEqualsAnUninterruptedRun) {
    const fs::path whole = dir_->path / "whole.safetensors",
                   parts = dir_->path / "parts.safetensors";
    ASSERT_EQ(train(whole, "--epochs 2").exitCode, 0);
    ASSERT_EQ(train(parts, "--epochs 1").exitCode, 0);
    EXPECT_EQ(loadField(parts).info.epoch, 1);
    const CliResult r = runCli("train --data " + quoted(data_) + " --val-points 24 --out " +
                                   quoted(parts) + " --epochs 2 --resume --threads 2",
                               dir_->path);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("resuming"), std::string::npos);
    const LoadedField a = loadField(whole), b = loadField(parts);
    EXPECT_EQ(b.info.epoch, 2);
    EXPECT_EQ(b.info.step, a.info.step);
    EXPECT_EQ(a.field.parameters(), b.field.parameters());
    EXPECT_EQ(a.align->parameters(), b.align->parameters());
    const auto la = readLog(whole), lb = readLog(parts);
    ASSERT_EQ(lb.size(), 2u);
    EXPECT_EQ(la[1].at("train_loss"), lb[1].at("train_loss"));
    EXPECT_EQ(untimedLog(whole), untimedLog(parts));

    const CliResult again = runCli("train --data " + quoted(data_) + " --val-points 24 --out " +
                                       quoted(parts) + " --epochs 2 --resume --seed 9",
                                   dir_->path);
    EXPECT_NE(again.exitCode, 0);
    EXPECT_NE(again.err.find("--seed"), std::string::npos) << again.err;
    const CliResult none = runCli("train --data " + quoted(data_) + " --val-points 24 --out " +
                                      quoted(dir_->path / "absent.safetensors") + " --resume",
                                  dir_->path);
    EXPECT_NE(none.exitCode, 0);
    EXPECT_NE(none.err.find("no checkpoint"), std::string::npos) << none.err;
}

TEST_F(TrainCli, MidEpochStopAndResumeEqualAnUninterruptedRun) {
    // --max-steps stops inside an epoch (6 viewpoints, 2 a step: 3 steps an epoch); a resume
    // continues at the checkpoint's batch, Adam state and running sums.
    const fs::path whole = dir_->path / "mid_whole.safetensors",
                   parts = dir_->path / "mid_parts.safetensors";
    const std::string opts = "--epochs 2 --batch-viewpoints 2 --log-every 1 --val-every 2";
    ASSERT_EQ(train(whole, opts).exitCode, 0);
    const CliResult first = train(parts, opts + " --max-steps 4");
    ASSERT_EQ(first.exitCode, 0) << first.err;
    EXPECT_NE(first.out.find("stopped at step 4"), std::string::npos) << first.out;
    const LoadedField stopped = loadField(parts);
    EXPECT_EQ(stopped.info.step, 4);
    EXPECT_EQ(stopped.info.epoch, 1);
    const CliResult second =
        train(parts,
              "--epochs 2 --batch-viewpoints 2 --log-every 1 --val-every 2 --resume --max-steps 5");
    ASSERT_EQ(second.exitCode, 0) << second.err;
    EXPECT_NE(second.out.find("resuming"), std::string::npos) << second.out;
    const CliResult third =
        runCli("train --data " + quoted(data_) + " --val-points 24 --out " + quoted(parts) +
                   " --resume --epochs 2 --threads 2 --log-every 1 --val-every 2",
               dir_->path);
    ASSERT_EQ(third.exitCode, 0) << third.err;
    const LoadedField a = loadField(whole), b = loadField(parts);
    EXPECT_EQ(b.info.step, 6);
    EXPECT_EQ(a.field.parameters(), b.field.parameters());
    EXPECT_EQ(a.align->parameters(), b.align->parameters());
    EXPECT_EQ(untimedLog(whole), untimedLog(parts));
    EXPECT_EQ(readLog(whole, "train").size(), 6u);
}

TEST_F(TrainCli, KilledAtTenRandomMomentsResumesBitIdentically) {
    // A checkpoint every step, so kills land before, inside and after checkpoint writes.
    const fs::path whole = dir_->path / "kill_whole.safetensors",
                   killed = dir_->path / "kill_parts.safetensors";
    const std::string opts = "--epochs 3 --log-every 1 --checkpoint-minutes 0";
    const auto t0 = std::chrono::steady_clock::now();
    ASSERT_EQ(train(whole, opts).exitCode, 0);
    const int wholeMs = int(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    std::mt19937 rng(11);
    std::uniform_int_distribution<int> delay(10, std::max(20, wholeMs));
    const std::string args =
        "train --data " + quoted(data_) + " --val-points 24 --out " + quoted(killed) +
        " --points 24 --max-viewpoints 6 --seed 3 --threads 2 --lr 1e-3 " + opts;
    const int wanted = killSweepCount(10);
    int kills = 0, exitCode = -1;
    for (int attempt = 0; attempt < 4 * wanted && kills < wanted; ++attempt) {
        const bool resume = fs::exists(checkpointPath(killed));
        const pid_t pid = spawnCli(args + (resume ? " --resume" : ""), dir_->path);
        if (!killAfter(pid, delay(rng), &exitCode)) {
            ASSERT_EQ(exitCode, 0) << slurpFile(dir_->path / "spawn_stderr.txt");
            std::error_code ec;  // it finished before the kill: start over for another one
            fs::remove(killed, ec);
            fs::remove(checkpointPath(killed), ec);
            fs::remove(trainingLogPath(killed), ec);
            continue;
        }
        ++kills;
        // Whatever the moment, what is on disk loads.
        if (fs::exists(killed)) {
            EXPECT_NO_THROW(loadField(killed)) << "kill " << kills;
        }
        if (fs::exists(checkpointPath(killed))) {
            EXPECT_NO_THROW(loadCheckpoint(checkpointPath(killed))) << "kill " << kills;
        }
    }
    EXPECT_EQ(kills, wanted);
    const bool resume = fs::exists(checkpointPath(killed));
    const CliResult last = runCli(args + (resume ? " --resume" : ""), dir_->path);
    ASSERT_EQ(last.exitCode, 0) << last.err;
    const LoadedField a = loadField(whole), b = loadField(killed);
    EXPECT_EQ(a.field.parameters(), b.field.parameters());
    EXPECT_EQ(a.align->parameters(), b.align->parameters());
    EXPECT_EQ(untimedLog(whole), untimedLog(killed));
}

TEST_F(TrainCli, ResumeNeedsTheCheckpointAndOutMustBeAFile) {
    const fs::path model = dir_->path / "lonely.safetensors";
    ASSERT_EQ(train(model, "--epochs 1 --no-align").exitCode, 0);
    fs::remove(checkpointPath(model));
    const CliResult r = train(model, "--epochs 2 --no-align --resume");
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find(checkpointPath(model).string()), std::string::npos) << r.err;
    const fs::path folder = dir_->path / "a_folder";
    fs::create_directories(folder);
    const CliResult f = train(folder, "--epochs 1");
    EXPECT_EQ(f.exitCode, 1);
    EXPECT_NE(f.err.find("is a folder"), std::string::npos) << f.err;
    EXPECT_FALSE(fs::exists(checkpointPath(folder)));
}

TEST_F(TrainCli, OutputsThatWouldOverwriteInputsAreRefused) {
    const fs::path model = dir_->path / "guard.safetensors";
    ASSERT_EQ(train(model, "--epochs 1 --no-align").exitCode, 0);
    fs::path cloudFile;
    for (const auto& e : fs::directory_iterator(data_))
        if (fs::exists(e.path() / "features" / "dino" / "embeddings.npy"))
            cloudFile = e.path() / "features" / "dino" / "embeddings.npy";
    ASSERT_TRUE(fs::exists(cloudFile));
    const std::string cloudBytes = slurpFile(cloudFile);
    const std::string modelBytes = slurpFile(model);
    const auto refused = [&](const std::string& args, const fs::path& kept,
                             const std::string& bytes) {
        const CliResult r = runCli(args, dir_->path);
        EXPECT_EQ(r.exitCode, 1) << args << "\n" << r.out << r.err;
        const bool named = r.err.find("would overwrite") != std::string::npos ||
                           r.err.find("is also the output of") != std::string::npos ||
                           r.err.find("lies inside the data folder") != std::string::npos;
        EXPECT_TRUE(named) << args << "\n" << r.err;
        EXPECT_EQ(slurpFile(kept), bytes) << args;
    };
    refused("train --data " + quoted(data_) + " --val-points 24 --out " + quoted(cloudFile) +
                " --epochs 1",
            cloudFile, cloudBytes);
    refused("eval-field --data " + quoted(data_) + " --model " + quoted(model) + " --out " +
                quoted(model),
            model, modelBytes);
    const fs::path report = dir_->path / "r.json";
    refused("eval-field --data " + quoted(data_) + " --model " + quoted(model) + " --out " +
                quoted(report) + " --markdown " + quoted(report),
            model, modelBytes);
    const fs::path connectivity = *fs::directory_iterator(data_ / "connectivity");
    const std::string connBytes = slurpFile(connectivity);
    refused("challenges --data " + quoted(data_) + " --out " + quoted(connectivity), connectivity,
            connBytes);
    std::vector<float> q(768, 0.f);
    q[0] = 1;
    const fs::path qFile = dir_->path / "guard_q.npy";
    writeNpy(qFile, {1, 768}, q);
    writeNpy(dir_->path / "guard_v.npy", {1, 3}, std::vector<float>{0, 0, 1});
    const std::string qBytes = slurpFile(qFile);
    refused("query --model " + quoted(model) + " --query " + quoted(qFile) + " --offsets " +
                quoted(dir_->path / "guard_v.npy") + " --out " + quoted(qFile),
            qFile, qBytes);
    const fs::path session = dir_->path / "P1.jsonl";
    std::ofstream(session) << "{\"raw\": \"participant session\"}\n";
    const std::string sessionBytes = slurpFile(session);
    refused("human-export " + quoted(session) + " --data " + quoted(data_) + " --challenges " +
                quoted(dir_->path / "none.json") + " --out " + quoted(session),
            session, sessionBytes);
}

TEST_F(TrainCli, DivergenceStopsWithoutWritingAModel) {
    const fs::path model = dir_->path / "nan.safetensors";
    const CliResult r = train(model, "--epochs 1", "1e30");
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("diverged"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(model));
    EXPECT_FALSE(fs::exists(checkpointPath(model)));
}

TEST_F(TrainCli, NaNEmbeddingsAreBlamedOnTheirCloudNotOnTheLearningRate) {
    TempDir copy("train_nan");
    const fs::path data = copy.path / "data";
    fs::copy(data_, data, fs::copy_options::recursive);
    int poisoned = 0;
    for (const auto& e : fs::directory_iterator(data)) {
        const fs::path file = e.path() / "features" / "dino" / "embeddings.npy";
        if (!fs::exists(file)) continue;
        const NpyArray a = readNpy(file, false);
        writeNpyF16(file, a.shape(), std::vector<uint16_t>(a.count(), uint16_t(0x7E00)));
        ++poisoned;
    }
    ASSERT_GT(poisoned, 0);
    const fs::path model = copy.path / "nan.safetensors";
    const CliResult r = runCli("train --data " + quoted(data) + " --val-points 24 --out " +
                                   quoted(model) + " --points 24 --max-viewpoints 6 --epochs 1",
                               copy.path);
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("embeddings.npy"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("row 0: the embedding holds NaN"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("diverged"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(model));
}

TEST_F(TrainCli, BaseModelWithoutAlignment) {
    const fs::path model = dir_->path / "base.safetensors";
    const CliResult r = train(model, "--epochs 1 --no-align");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const LoadedField f = loadField(model);
    EXPECT_FALSE(f.align.has_value());
    EXPECT_TRUE(f.info.training.rotate);  // the paper augments base and aligned alike
    const fs::path plain = dir_->path / "base_norot.safetensors";
    ASSERT_EQ(train(plain, "--epochs 1 --no-align --no-rotate").exitCode, 0);
    EXPECT_FALSE(loadField(plain).info.training.rotate);  // kept for the study
}

TEST_F(TrainCli, ExportedHalfFieldIsStampedAndFitsOnlyItsWorld) {
    const fs::path model = dir_->path / "export_src.safetensors";
    ASSERT_EQ(train(model, "--epochs 1").exitCode, 0);
    const LoadedField trained = loadField(model);
    EXPECT_EQ(trained.info.world, "synthhouse:tiny:5");  // train stamps its world
    EXPECT_FALSE(trained.info.worldFingerprint.empty());
    const fs::path shipped = dir_->path / "export_f16.safetensors";
    const CliResult e = runCli(
        "export-field " + quoted(model) + " --data " + quoted(data_) + " --out " + quoted(shipped),
        dir_->path);
    ASSERT_EQ(e.exitCode, 0) << e.err;
    EXPECT_LT(fs::file_size(shipped), fs::file_size(model) * 6 / 10);
    const LoadedField half = loadField(shipped);
    ASSERT_TRUE(half.align.has_value());
    EXPECT_EQ(half.info.worldFingerprint, trained.info.worldFingerprint);
    EXPECT_NEAR(half.field.parameters()[7], trained.field.parameters()[7], 1e-3);
    // The shipped file names its world, not a folder of the machine it was trained on.
    EXPECT_EQ(half.info.training.data, "synthhouse:tiny:5");
    EXPECT_EQ(trained.info.training.data.find(data_.filename().string()) != std::string::npos,
              true);

    const CliResult fits =
        runCli("field-info " + quoted(shipped) + " --data " + quoted(data_), dir_->path);
    EXPECT_EQ(fits.exitCode, 0) << fits.out << fits.err;
    EXPECT_NE(fits.out.find("fits"), std::string::npos) << fits.out;
    // Another world: the same folder claiming another seed.
    const fs::path other = dir_->path / "other_world";
    fs::create_directories(other);
    std::ofstream(other / "synthhouse.json") << R"({"preset":"tiny","seed":6})";
    const CliResult misfit =
        runCli("field-info " + quoted(shipped) + " --data " + quoted(other), dir_->path);
    EXPECT_EQ(misfit.exitCode, 3);
    EXPECT_NE(misfit.out.find("synthhouse:tiny:6"), std::string::npos) << misfit.out;
}

TEST_F(TrainCli, QueryWritesMuAndVariance) {
    const fs::path model = dir_->path / "q.safetensors";
    ASSERT_EQ(train(model, "--epochs 1 --no-align").exitCode, 0);
    std::vector<float> q(768, 0.f);
    q[5] = 0.6f;
    q[300] = 0.8f;
    writeNpy(dir_->path / "q.npy", {1, 768}, q);
    const std::vector<float> v{0, 0, 0, 1, 0, 0, 0, 2, 0, -1, -1, 0.5f, 0.3f, 0.2f, 0.1f};
    writeNpy(dir_->path / "v.npy", {5, 3}, v);
    const fs::path out = dir_->path / "mu.npy";
    const CliResult r =
        runCli("query --model " + quoted(model) + " --query " + quoted(dir_->path / "q.npy") +
                   " --offsets " + quoted(dir_->path / "v.npy") + " --out " + quoted(out),
               dir_->path);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const NpyArray mu = readNpy(out);
    const NpyArray var = readNpy(dir_->path / "mu.var.npy");
    EXPECT_EQ(mu.shape(), (std::vector<size_t>{5, 768}));
    EXPECT_EQ(var.shape(), (std::vector<size_t>{5}));
    const auto m = mu.values<float>();
    const auto s = var.values<float>();
    const LoadedField f = loadField(model);
    Eigen::MatrixXf want;
    Eigen::VectorXf wantVar;
    f.field.predict(q.data(), Eigen::Map<const Eigen::Matrix3Xf>(v.data(), 3, 5), want, wantVar);
    for (int k = 0; k < 5; ++k) {
        double norm = 0;
        for (int e = 0; e < 768; ++e)
            norm += double(m[size_t(k) * 768 + e]) * m[size_t(k) * 768 + e];
        EXPECT_NEAR(norm, 1.0, 1e-4);
        EXPECT_GT(s[size_t(k)], 0.f);
        EXPECT_FLOAT_EQ(s[size_t(k)], wantVar(k));
        EXPECT_FLOAT_EQ(m[size_t(k) * 768 + 7], want(7, k));
    }
    writeNpy(dir_->path / "q512.npy", {512}, std::vector<float>(512, 0.04f));
    const CliResult wrongE =
        runCli("query --model " + quoted(model) + " --query " + quoted(dir_->path / "q512.npy") +
                   " --offsets " + quoted(dir_->path / "v.npy") + " --out " + quoted(out),
               dir_->path);
    EXPECT_EQ(wrongE.exitCode, 1);
    EXPECT_NE(wrongE.err.find("q512.npy"), std::string::npos) << wrongE.err;
    EXPECT_NE(wrongE.err.find("768"), std::string::npos) << wrongE.err;
    // An all-zero query and an offset no building has are refused, and nothing is written.
    writeNpy(dir_->path / "zero.npy", {768}, std::vector<float>(768, 0.f));
    writeNpy(dir_->path / "far.npy", {2, 3}, std::vector<float>{0, 0, 0, 1e30f, 0, 0});
    const fs::path none = dir_->path / "none.npy";
    for (const auto& [query, offsets, needle] : {std::tuple{"zero.npy", "v.npy", "all zeros"},
                                                 std::tuple{"q.npy", "far.npy", "offset 1"}}) {
        const CliResult bad =
            runCli("query --model " + quoted(model) + " --query " + quoted(dir_->path / query) +
                       " --offsets " + quoted(dir_->path / offsets) + " --out " + quoted(none),
                   dir_->path);
        EXPECT_EQ(bad.exitCode, 1) << query;
        EXPECT_NE(bad.err.find(needle), std::string::npos) << bad.err;
        EXPECT_FALSE(fs::exists(none));
        EXPECT_FALSE(fs::exists(dir_->path / "none.var.npy"));
    }
}

TEST_F(TrainCli, BadModelFilesAreNamed) {
    const fs::path junk = dir_->path / "junk.safetensors";
    std::ofstream(junk, std::ios::binary) << "this is not a model at all";
    writeNpy(dir_->path / "v1.npy", {1, 3}, std::vector<float>{0, 0, 0});
    writeNpy(dir_->path / "q1.npy", {768}, std::vector<float>(768, 0.03f));
    for (const fs::path& m : {junk, dir_->path / "missing.safetensors"}) {
        const CliResult r =
            runCli("query --model " + quoted(m) + " --query " + quoted(dir_->path / "q1.npy") +
                       " --offsets " + quoted(dir_->path / "v1.npy") + " --out " +
                       quoted(dir_->path / "o.npy"),
                   dir_->path);
        EXPECT_EQ(r.exitCode, 1);
        EXPECT_NE(r.err.find(m.filename().string()), std::string::npos) << r.err;
    }
    const CliResult resume = runCli(
        "train --data " + quoted(data_) + " --val-points 24 --out " + quoted(junk) + " --resume",
        dir_->path);
    EXPECT_EQ(resume.exitCode, 1);
    EXPECT_NE(resume.err.find("junk.safetensors"), std::string::npos) << resume.err;
}
