// proreff view's agents mode end to end, headless and scripted on the tiny SynthHouse world: the
// colour bar and the cells colouring in the written screenshots, and `--runs` replaying a `proreff
// search` run folder with what it skipped on stderr and bad input as exit codes. What the mode
// holds (stepping, scrubbing, replay, live) is tested in-process: tests/studio/agents_*_test.cpp.
#include <gtest/gtest.h>

#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "core/search/challenge_io.h"
#include "run_cli.h"

using namespace proreff;
using namespace proreff::test;
namespace fs = std::filesystem;

namespace {

class StudioAgents : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        dir_ = new TempDir("studio_agents");
        const fs::path data = dir_->path / "data";
        makeTinyWorld(data, dir_->path);
        if (HasFatalFailure()) return;
        makeTinyChallenges(data, dir_->path / "c.json", dir_->path);
        if (HasFatalFailure()) return;
        writeRandomField(dir_->path / "field.safetensors");
    }
    static void TearDownTestSuite() {
        delete dir_;
        dir_ = nullptr;
    }

    static fs::path path(const std::string& name) { return dir_->path / name; }
    static std::string data() { return quoted(path("data")); }

    /// A challenge whose episode takes several decisions for qf-dino (the first long one).
    static std::string longChallenge() {
        const ChallengeSet set = readChallenges(path("c.json"));
        for (const Challenge& c : set.challenges)
            if (c.multiFloor) return c.id;
        return set.challenges.back().id;
    }

    CliResult view(const std::string& script, const std::string& extra) {
        std::ofstream(path("script.txt")) << script;
        return runCli("view --data " + data() + " --size 640x360 " + extra + " --script " +
                          quoted(path("script.txt")),
                      dir_->path);
    }

    static TempDir* dir_;
};

TempDir* StudioAgents::dir_ = nullptr;

}  // namespace

TEST_F(StudioAgents, TheColourBarShowsTheSimilarityRange) {
    const fs::path on = path("bar_on.png"), off = path("bar_off.png");
    const CliResult r =
        view("step 1\nscreenshot " + on.string() + "\nui off\nscreenshot " + off.string() + "\n",
             "--challenges " + quoted(path("c.json")) + " --challenge " + longChallenge() +
                 " --agents proreff,qf-dino --model " + quoted(path("field.safetensors")));
    ASSERT_EQ(r.exitCode, 0) << r.err << r.out;
    const cv::Mat a = cv::imread(on.string()), b = cv::imread(off.string());
    ASSERT_FALSE(a.empty());
    ASSERT_EQ(a.size(), b.size());
    // The bar's top (viridis yellow) in the top-right corner (the right column), only with the
    // UI drawn.
    auto yellow = [](const cv::Mat& img) {
        int n = 0;
        for (int y = 0; y < 120; ++y)
            for (int x = img.cols - 150; x < img.cols - 8; ++x) {
                const cv::Vec3b p = img.at<cv::Vec3b>(y, x);  // BGR
                n += p[2] > 200 && p[1] > 180 && p[0] < 90;
            }
        return n;
    };
    EXPECT_GE(yellow(a) - yellow(b), 40) << "no colour bar top in the corner";
}

TEST_F(StudioAgents, CellsColourOnlyTheProreffViewportByItsLoggedCellScores) {
    const std::string id = longChallenge();
    const fs::path sim = path("cells_sim.png"), cells = path("cells.png"), l1 = path("cells1.png");
    const CliResult r =
        view("ui off\nstep 3\nscreenshot " + sim.string() + "\ncolor cells\nscreenshot " +
                 cells.string() + "\nlevel 1\nscreenshot " + l1.string() +
                 "\nui on\nframes 1\nlevel 7\n",
             "--challenges " + quoted(path("c.json")) + " --challenge " + id +
                 " --agents proreff,qf-dino --model " + quoted(path("field.safetensors")));
    EXPECT_NE(r.exitCode, 0) << "level 7 is out of range";
    EXPECT_NE(r.err.find("level 7 out of range: the levels are 0..1"), std::string::npos) << r.err;
    const cv::Mat a = cv::imread(sim.string()), b = cv::imread(cells.string()),
                  c = cv::imread(l1.string());
    ASSERT_FALSE(a.empty());
    ASSERT_EQ(a.size(), b.size());
    ASSERT_EQ(a.size(), c.size());
    const int half = a.cols / 2;
    auto changed = [&](const cv::Mat& x, const cv::Mat& y, int x0, int w) {
        cv::Mat diff;
        cv::absdiff(x(cv::Rect(x0, 0, w, x.rows)), y(cv::Rect(x0, 0, w, y.rows)), diff);
        return cv::countNonZero(diff.reshape(1) > 20);
    };
    EXPECT_GT(changed(a, b, 0, half - 4), 200)
        << "the proreff viewport kept its similarity colours";
    EXPECT_EQ(changed(a, b, half + 4, half - 4), 0) << "qf-dino logs no cell scores";
    EXPECT_GT(changed(b, c, 0, half - 4), 50) << "the levels drew the same cell scores";
}

TEST_F(StudioAgents, RunsReplayFromTheCommandLineSayingWhatTheySkipped) {
    const fs::path runs = path("runs");
    const std::string id = longChallenge();
    ChallengeSet single = readChallenges(path("c.json"));  // one challenge keeps the run short
    std::erase_if(single.challenges, [&](const Challenge& c) { return c.id != id; });
    writeChallenges(path("one.json"), single);
    CliResult r = runCli("search --data " + data() + " --challenges " + quoted(path("one.json")) +
                             " --agents bfs,qf-dino --seed 3 --out " + quoted(runs),
                         dir_->path);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    r = view("run\nscreenshot " + path("replay.png").string() + "\n",
             "--runs " + quoted(runs) + " --challenge " + id);
    ASSERT_EQ(r.exitCode, 0) << r.err << r.out;
    EXPECT_FALSE(cv::imread(path("replay.png").string()).empty());
    EXPECT_EQ(r.err.find("left out"), std::string::npos) << r.err;

    // A run cut mid-line (still writing, or killed) replays what is complete, and says so.
    { std::ofstream(runs / "episodes.jsonl", std::ios::app) << "{\"agent\": \"bf"; }
    r = view("run\n", "--runs " + quoted(runs) + " --challenge " + id);
    ASSERT_EQ(r.exitCode, 0) << r.err << r.out;
    EXPECT_NE(r.err.find("episodes.jsonl: line 3"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("left out"), std::string::npos) << r.err;

    r = view("challenge nope\n", "--runs " + quoted(runs));
    EXPECT_NE(r.exitCode, 0);
    EXPECT_NE(r.err.find("unknown challenge 'nope'"), std::string::npos) << r.err;
    r = view("step\n", "");
    EXPECT_NE(r.exitCode, 0);
    EXPECT_NE(r.err.find("--challenges"), std::string::npos) << r.err;
}
