// Issue 26's findings, each reproduced on the tiny world as a new user found it and now refused:
// outputs over inputs (1), bad cloud contents (2, 5), runs resumed on other data and writers
// without locks (4), challenge files checked by every verb that reads one (6), empty inputs (7),
// a killed writer's leftover temporary (9). The full disk (3) is in disk_full_test.cpp and the
// options (8) in tests/cli.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>

#include "core/io/file_lock.h"
#include "core/io/npy.h"
#include "core/search/challenge_io.h"
#include "core/world/data_folder.h"
#include "run_cli.h"

using namespace proreff;
using namespace proreff::test;
namespace fs = std::filesystem;

namespace {

void writeFileBytesForTest(const fs::path& file, const std::string& bytes) {
    std::ofstream(file, std::ios::binary | std::ios::trunc) << bytes;
}

class Reliability : public ::testing::Test {
  protected:
    void SetUp() override {
        makeTinyWorld(data_, dir_.path, "--encoder synth-dino");
        if (HasFatalFailure()) return;
        makeTinyChallenges(data_, challenges_, dir_.path);
        if (HasFatalFailure()) return;
        scan_ = readChallenges(challenges_).challenges.front().scan;  // a test building
        writeRandomField(model_);
    }
    CliResult run(const std::string& args) { return runCli(args, dir_.path); }
    /// Runs a command that must be refused: exit 1, `needle` in its error, `keep` unchanged.
    void expectRefused(const std::string& args, const std::string& needle, const fs::path& keep) {
        const std::string before = slurpFile(keep);
        const CliResult r = run(args);
        EXPECT_EQ(r.exitCode, 1) << args << "\n" << r.out << r.err;
        EXPECT_NE(r.err.find(needle), std::string::npos) << args << "\n" << r.err;
        EXPECT_EQ(slurpFile(keep), before) << keep << " changed by: " << args;
    }
    fs::path firstFile(const fs::path& dir, const std::string& ext) const {
        for (const auto& e : fs::directory_iterator(dir))
            if (e.path().extension() == ext) return e.path();
        ADD_FAILURE() << "no " << ext << " in " << dir;
        return {};
    }
    fs::path cloud() const { return data_ / scan_ / "features" / "dino"; }

    TempDir dir_{"reliability"};
    fs::path data_ = dir_.path / "data", challenges_ = dir_.path / "c.json",
             model_ = dir_.path / "m.safetensors";
    std::string scan_;
};

}  // namespace

TEST_F(Reliability, NoVerbWritesOverItsInputs) {
    const std::string view =
        "view --data " + quoted(data_) + " --scan " + scan_ + " --model " + quoted(model_);
    expectRefused(view + " --screenshot " + quoted(model_), "--screenshot", model_);
    const fs::path script = dir_.path / "s.txt";
    std::ofstream(script) << "query kettle\nscreenshot " << script.string() << "\n";
    expectRefused(view + " --script " + quoted(script) + " --screenshot " + quoted(script),
                  "the script", script);
    expectRefused(view + " --script " + quoted(script), "refusing to write", script);
    const fs::path jpg = firstFile(data_ / scan_ / "undistorted_color_images", ".jpg");
    expectRefused(view + " --screenshot " + quoted(jpg), "the data folder", jpg);
    const fs::path depth = firstFile(data_ / scan_ / "undistorted_depth_images", ".png");
    expectRefused(view + " --screenshot " + quoted(depth), "the data folder", depth);

    const fs::path graph = connectivityPath(data_, scan_);
    const std::string calib = "calibration --data " + quoted(data_) + " --max-images 2 ";
    expectRefused(calib + "--json " + quoted(graph), "--json", graph);
    expectRefused(calib + "--markdown " + quoted(graph), "--markdown", graph);
    expectRefused(calib + "--json " + quoted(scanListPath(data_)), "the data folder",
                  scanListPath(data_));
    const fs::path a = dir_.path / "a.json";
    const CliResult twice = run(calib + "--json " + quoted(a) + " --markdown " + quoted(a));
    EXPECT_EQ(twice.exitCode, 1);
    EXPECT_NE(twice.err.find("is also the output of --json"), std::string::npos) << twice.err;
    EXPECT_FALSE(fs::exists(a));

    const fs::path manifest = data_ / "synthhouse.json";
    expectRefused("export-field " + quoted(model_) + " --out " + quoted(manifest), "--out",
                  manifest);
    expectRefused("export-field " + quoted(model_) + " --out " + quoted(model_), "--out", model_);
    const fs::path runsInData = data_ / "runs";
    const CliResult s = run("search --data " + quoted(data_) + " --challenges " +
                            quoted(challenges_) + " --agents bfs --out " + quoted(runsInData));
    EXPECT_EQ(s.exitCode, 1) << s.err;
    EXPECT_NE(s.err.find("the data folder"), std::string::npos) << s.err;
    EXPECT_FALSE(fs::exists(runsInData));
}

TEST_F(Reliability, GenerateReplacesAWorldOnlyWithForceAndThenWhole) {
    const fs::path manifest = data_ / "synthhouse.json";
    const std::string gen = "generate --preset tiny --no-images --seed 1 --out " + quoted(data_);
    expectRefused(gen, "--force", manifest);
    EXPECT_TRUE(fs::exists(cloud() / "meta.json")) << "the clouds are kept";
    const CliResult r = run(gen + " --force");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(nlohmann::json::parse(slurpFile(manifest))["seed"], 1);
    EXPECT_FALSE(fs::exists(cloud())) << "replaced whole: no orphaned clouds";
    EXPECT_FALSE(fs::exists(data_.string() + ".partial"));
    EXPECT_FALSE(fs::exists(data_.string() + ".old"));
    // A folder of other files is never replaced, even with --force.
    const fs::path other = dir_.path / "notes";
    fs::create_directories(other);
    std::ofstream(other / "todo.txt") << "mine";
    expectRefused("generate --preset tiny --no-images --force --out " + quoted(other),
                  "no data folder", other / "todo.txt");
}

TEST_F(Reliability, BadCloudContentsAreRefusedByEveryVerbBeforeAnyWork) {
    // 300 NaN floats at the start of each building's positions (finding 2).
    std::map<fs::path, std::string> good;
    for (const std::string& scan : readScanList(scanListPath(data_))) {
        const fs::path positions = data_ / scan / "features" / "dino" / "positions.npy";
        good[positions] = slurpFile(positions);
        NpyArray a = readNpy(positions);
        std::vector<float> p(a.values<float>().begin(), a.values<float>().end());
        for (size_t i = 0; i < 300 && i < p.size(); ++i) p[i] = std::nanf("");
        writeNpy(positions, {p.size() / 3, 3}, std::span<const float>(p));
    }
    const fs::path runs = dir_.path / "runs";
    const std::string d = " --data " + quoted(data_);
    for (const std::string& args :
         {"search" + d + " --challenges " + quoted(challenges_) + " --agents qf-dino --out " +
              quoted(runs),
          "train" + d + " --out " + quoted(dir_.path / "t.safetensors") +
              " --epochs 1 --points 24 --max-viewpoints 6 --val-points 24",
          "eval-field" + d + " --allow-foreign-field --model " + quoted(model_) + " --out " +
              quoted(dir_.path / "e.json"),
          "export-cloud" + d + " --scan " + scan_ + " --out " + quoted(dir_.path / "c.ply"),
          "view" + d + " --scan " + scan_ + " --screenshot " + quoted(dir_.path / "v.png")}) {
        const CliResult r = run(args);
        EXPECT_EQ(r.exitCode, 1) << args << "\n" << r.err;
        EXPECT_NE(r.err.find("positions.npy: row 0: position (nan"), std::string::npos)
            << args << "\n"
            << r.err;
    }
    EXPECT_FALSE(fs::exists(runs / "episodes.jsonl")) << "no partial run";
    EXPECT_FALSE(fs::exists(dir_.path / "e.json"));
    for (const auto& [file, bytes] : good) writeFileBytesForTest(file, bytes);

    // A camera index the rig does not have, and an all-zero embedding (finding 5).
    const fs::path camera = cloud() / "camera.npy";
    const std::string goodCamera = slurpFile(camera);
    {
        NpyArray a = readNpy(camera);
        std::vector<uint8_t> c(a.values<uint8_t>().begin(), a.values<uint8_t>().end());
        c[c.size() / 2] = 200;
        writeNpy(camera, DType::U8, {c.size()}, c.data());
    }
    const CliResult r = run("search" + d + " --challenges " + quoted(challenges_) +
                            " --agents qf-dino --out " + quoted(runs));
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("camera.npy: row"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("camera 200 outside the rig's 18 images"), std::string::npos) << r.err;
    writeFileBytesForTest(camera, goodCamera);
    // In a train building: train reads the train and val splits.
    const std::string trainScan = readScanList(splitListPath(data_, "train")).front();
    const fs::path embeddings = data_ / trainScan / "features" / "dino" / "embeddings.npy";
    {
        NpyArray a = readNpy(embeddings);
        const size_t n = a.shape()[0], dim = a.shape()[1];
        std::vector<uint16_t> e(a.values<uint16_t>().begin(), a.values<uint16_t>().end());
        std::fill(e.begin() + 5 * dim, e.begin() + 6 * dim, uint16_t(0));
        writeNpy(embeddings, DType::F16, {n, dim}, e.data());
    }
    const CliResult t = run("train" + d + " --out " + quoted(dir_.path / "t.safetensors") +
                            " --epochs 1 --points 24 --max-viewpoints 6 --val-points 24");
    EXPECT_EQ(t.exitCode, 1);
    EXPECT_NE(t.err.find("embeddings.npy: row 5: the embedding is all zeros"), std::string::npos)
        << t.err;
    EXPECT_FALSE(fs::exists(dir_.path / "t.safetensors"));
}

TEST_F(Reliability, ResumesOnOtherDataAndConcurrentWritersAreRefused) {
    const fs::path runs = dir_.path / "runs";
    const std::string search = "search --data " + quoted(data_) + " --challenges " +
                               quoted(challenges_) + " --agents bfs --out " + quoted(runs);
    ASSERT_EQ(run(search).exitCode, 0);
    const nlohmann::json recorded = nlohmann::json::parse(slurpFile(runs / "run.json"));
    ASSERT_TRUE(recorded.contains("data_fingerprints")) << recorded.dump(1);
    EXPECT_TRUE(recorded["data_fingerprints"]["clouds"].contains(scan_ + "/dino"));
    const std::string episodes = slurpFile(runs / "episodes.jsonl");
    // Another cloud of the same world (another grid): the search and train resumes refuse it.
    const fs::path model = dir_.path / "t.safetensors";
    const std::string train = "train --data " + quoted(data_) + " --out " + quoted(model) +
                              " --points 24 --max-viewpoints 6 --val-points 24 --seed 3";
    ASSERT_EQ(run(train + " --epochs 1").exitCode, 0);
    ASSERT_EQ(
        run("extract --data " + quoted(data_) + " --encoder synth-dino --grid 6 --force").exitCode,
        0);
    const CliResult s = run(search);
    EXPECT_EQ(s.exitCode, 1);
    EXPECT_NE(s.err.find("holds a run on other data"), std::string::npos) << s.err;
    EXPECT_EQ(slurpFile(runs / "episodes.jsonl"), episodes);
    const CliResult t = run(train + " --epochs 2 --resume");
    EXPECT_EQ(t.exitCode, 1);
    EXPECT_NE(t.err.find("trained on other feature clouds"), std::string::npos) << t.err;

    // One train per --out and one extraction per cloud: a second one fails at once, naming it.
    {
        const FileLock held(model.string() + ".lock", model.string(), "this test");
        const CliResult busy = run(train + " --epochs 1");
        EXPECT_EQ(busy.exitCode, 1);
        EXPECT_NE(busy.err.find("in use by another proreff train"), std::string::npos) << busy.err;
    }
    {
        const FileLock held(cloud().string() + ".lock", cloud().string(), "this test");
        const CliResult busy =
            run("extract --data " + quoted(data_) + " --encoder synth-dino --grid 6 --force");
        EXPECT_EQ(busy.exitCode, 1);
        EXPECT_NE(busy.err.find("in use by another proreff extract"), std::string::npos)
            << busy.err;
    }
}

TEST_F(Reliability, EveryVerbThatReadsAChallengeFileChecksIt) {
    ChallengeSet set = readChallenges(challenges_);
    int made = 0;
    const auto broken = [&](const std::function<void(Challenge&)>& change) {
        ChallengeSet b = set;
        change(b.challenges.front());
        const fs::path f = dir_.path / ("broken" + std::to_string(made++) + ".json");
        writeChallenges(f, b);
        return f;
    };
    const Challenge& first = set.challenges.front();
    const std::vector<std::pair<fs::path, std::string>> cases = {
        {broken([](Challenge& c) { c.target = "unicorn"; }), "is not an object category"},
        {broken([&](Challenge& c) {
             c.goals.push_back(c.start);
             c.goalFloors.push_back(c.startFloor);
         }),
         "is one of its goals"},
        {broken([](Challenge& c) { c.multiFloor = !c.multiFloor; }), "multi_floor"},
    };
    const fs::path session = dir_.path / "session.jsonl";
    std::ofstream(session) << "";
    for (const auto& [file, needle] : cases) {
        for (const std::string& args :
             {"view --data " + quoted(data_) + " --challenges " + quoted(file) +
                  " --agents bfs,qf-dino --screenshot " + quoted(dir_.path / "v.png"),
              "figures --data " + quoted(data_) + " --challenges " + quoted(file) +
                  " --challenge " + first.id + " --agents bfs --out " + quoted(dir_.path / "f"),
              "human-export " + quoted(session) + " --data " + quoted(data_) + " --challenges " +
                  quoted(file) + " --out " + quoted(dir_.path / "h.jsonl")}) {
            const CliResult r = run(args);
            EXPECT_EQ(r.exitCode, 1) << args << "\n" << r.err;
            EXPECT_NE(r.err.find(needle), std::string::npos) << args << "\n" << r.err;
            EXPECT_NE(r.err.find(first.id), std::string::npos) << args << "\n" << r.err;
        }
    }
    EXPECT_FALSE(fs::exists(dir_.path / "v.png"));
    EXPECT_FALSE(fs::exists(dir_.path / "h.jsonl"));
    // An empty challenge file is an error everywhere, not empty tables.
    set.challenges.clear();
    const fs::path empty = dir_.path / "empty.json";
    std::ofstream(empty) << R"({"format":"proreff-challenges","version":1,"challenges":[]})";
    const CliResult r = run("search --data " + quoted(data_) + " --challenges " + quoted(empty) +
                            " --agents bfs --out " + quoted(dir_.path / "runs"));
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("holds no challenges"), std::string::npos) << r.err;
}

TEST_F(Reliability, EmptyInputsAreErrorsThatNameTheFile) {
    const fs::path empty = dir_.path / "empty.jsonl";
    std::ofstream(empty) << "";
    const CliResult report = run("report " + quoted(empty));
    EXPECT_EQ(report.exitCode, 1);
    EXPECT_NE(report.err.find("no episodes"), std::string::npos) << report.err;
    const CliResult human =
        run("human-export " + quoted(empty) + " --data " + quoted(data_) + " --challenges " +
            quoted(challenges_) + " --out " + quoted(dir_.path / "h.jsonl"));
    EXPECT_EQ(human.exitCode, 1);
    EXPECT_NE(human.err.find(empty.string() + ": holds no actions"), std::string::npos)
        << human.err;
    EXPECT_FALSE(fs::exists(dir_.path / "h.jsonl"));
    // A blank line in a replayed run is said aloud.
    const fs::path runs = dir_.path / "runs";
    ASSERT_EQ(run("search --data " + quoted(data_) + " --challenges " + quoted(challenges_) +
                  " --agents bfs,dfs --out " + quoted(runs))
                  .exitCode,
              0);
    std::ofstream(runs / "episodes.jsonl", std::ios::app) << "\n";
    const CliResult view = run("view --data " + quoted(data_) + " --runs " + quoted(runs) +
                               " --screenshot " + quoted(dir_.path / "v.png"));
    EXPECT_EQ(view.exitCode, 0) << view.err;
    EXPECT_NE(view.err.find("1 blank line skipped"), std::string::npos) << view.err;
}

TEST_F(Reliability, AKilledTrainsTemporaryCheckpointIsRemovedByTheNextRun) {
    const fs::path model = dir_.path / "t.safetensors";
    // A dead process's half-written checkpoint, as a kill mid-checkpoint leaves it.
    const pid_t child = ::fork();
    if (child == 0) ::_exit(0);
    ASSERT_GT(child, 0);
    ::waitpid(child, nullptr, 0);
    const fs::path leftover =
        checkpointPath(model).string() + ".tmp-" + std::to_string(child) + "-0";
    std::ofstream(leftover) << std::string(1 << 20, 'x');
    const CliResult r = run("train --data " + quoted(data_) + " --out " + quoted(model) +
                            " --points 24 --max-viewpoints 6 --val-points 24 --epochs 1");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_FALSE(fs::exists(leftover));
    for (const auto& e : fs::directory_iterator(dir_.path))
        EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << e.path();
}
