// proreff view's agents mode, headless and scripted on the tiny SynthHouse world: proreff (a
// random-weight field) and qf-dino stepped side by side, the timeline scrubbing back through the
// episode logs, and the replay of a `proreff search` run folder without running an agent.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <regex>

#include "core/search/challenge_io.h"
#include "core/search/episode_io.h"
#include "run_cli.h"

using namespace proreff;
using namespace proreff::test;
namespace fs = std::filesystem;

namespace {

/// Per agent, the path points of the last "step K of N:" summary line that has step `k`.
std::map<std::string, int> pathPoints(const std::string& out, int k) {
    std::map<std::string, int> found;
    const std::regex line("step " + std::to_string(k) + " of [0-9]+:([^\n]*)");
    const std::regex agent(R"(([a-z-]+) path ([0-9]+) visited)");
    for (auto it = std::sregex_iterator(out.begin(), out.end(), line); it != std::sregex_iterator();
         ++it) {
        found.clear();
        const std::string rest = (*it)[1];
        for (auto a = std::sregex_iterator(rest.begin(), rest.end(), agent);
             a != std::sregex_iterator(); ++a)
            found[(*a)[1]] = std::stoi((*a)[2]);
    }
    return found;
}

/// The step of the last "step K of N:" line before `marker` (-1 when none).
int lastStepShown(const std::string& out, const std::string& marker) {
    const std::string head = out.substr(0, out.find(marker));
    const std::regex line("step ([0-9]+) of [0-9]+:");
    int k = -1;
    for (auto it = std::sregex_iterator(head.begin(), head.end(), line);
         it != std::sregex_iterator(); ++it)
        k = std::stoi((*it)[1]);
    return k;
}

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

TEST_F(StudioAgents, ProreffAndQfDinoStepSideBySideAndTheTimelineScrubsBack) {
    const std::string id = longChallenge();
    const fs::path shot = path("agents.png"), back = path("agents_back.png");
    const CliResult r = view(
        "step 3\nscreenshot " + shot.string() + "\ntimeline 1\nscreenshot " + back.string() + "\n",
        "--challenges " + quoted(path("c.json")) + " --challenge " + id +
            " --agents proreff,qf-dino --model " + quoted(path("field.safetensors")));
    ASSERT_EQ(r.exitCode, 0) << r.err << r.out;
    const cv::Mat img = cv::imread(shot.string());
    ASSERT_FALSE(img.empty());
    EXPECT_EQ(img.cols, 640);
    EXPECT_EQ(img.rows, 360);

    const int after3 = lastStepShown(r.out, "wrote");
    ASSERT_GE(after3, 2) << "an agent should take at least two decisions: " << r.out;
    ASSERT_LE(after3, 3);
    const auto full = pathPoints(r.out, after3), one = pathPoints(r.out, 1);
    ASSERT_EQ(full.size(), 2u) << r.out;
    ASSERT_EQ(one.size(), 2u) << r.out;
    EXPECT_TRUE(full.count("proreff") && full.count("qf-dino")) << r.out;
    int fewer = 0;
    for (const auto& [agent, n] : one) {
        EXPECT_LE(n, full.at(agent)) << agent;
        fewer += n < full.at(agent);
    }
    EXPECT_GE(fewer, 1) << "timeline 1 should draw fewer path points than step " << after3;
    const cv::Mat img1 = cv::imread(back.string());
    ASSERT_EQ(img1.size(), img.size());
    cv::Mat diff;
    cv::absdiff(img, img1, diff);
    EXPECT_GT(cv::countNonZero(diff.reshape(1) > 20), 50) << "scrubbing changed no pixels";
}

TEST_F(StudioAgents, BackgroundStepsKeepDrawingAndEndWhereBlockingStepsDo) {
    const std::string id = longChallenge();
    const std::string agents = "--challenges " + quoted(path("c.json")) + " --challenge " + id +
                               " --agents proreff,qf-dino --model " +
                               quoted(path("field.safetensors"));
    const fs::path mid = path("background_mid.png"), end = path("background_end.png");
    const CliResult blocking = view("step 3\n", agents);
    ASSERT_EQ(blocking.exitCode, 0) << blocking.err << blocking.out;
    // As the Step button: the decisions run on the worker while frames are drawn from the
    // tracks' copies; `wait` takes them in.
    const CliResult background = view("step 3 background\nframes 4\nscreenshot " + mid.string() +
                                          "\nwait\nscreenshot " + end.string() + "\n",
                                      agents);
    ASSERT_EQ(background.exitCode, 0) << background.err << background.out;
    EXPECT_NE(background.out.find("agents: deciding"), std::string::npos) << background.out;
    const int steps = lastStepShown(blocking.out + "\nEND", "END");
    ASSERT_GE(steps, 2) << blocking.out;
    EXPECT_EQ(lastStepShown(background.out + "\nEND", "END"), steps) << background.out;
    EXPECT_EQ(pathPoints(background.out, steps), pathPoints(blocking.out, steps))
        << background.out << "\n---\n"
        << blocking.out;
    EXPECT_FALSE(cv::imread(mid.string()).empty());
    EXPECT_FALSE(cv::imread(end.string()).empty());

    const CliResult bad = view("step 2 later\n", agents);
    EXPECT_NE(bad.exitCode, 0);
    EXPECT_NE(bad.err.find("expected 'background', got 'later'"), std::string::npos) << bad.err;
}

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

TEST_F(StudioAgents, ARunFolderReplaysAndScrubsWithoutRunningAnAgent) {
    const fs::path runs = path("runs");
    const std::string id = longChallenge();
    ChallengeSet single = readChallenges(path("c.json"));  // one challenge keeps the run short
    std::erase_if(single.challenges, [&](const Challenge& c) { return c.id != id; });
    writeChallenges(path("one.json"), single);
    CliResult r = runCli("search --data " + data() + " --challenges " + quoted(path("one.json")) +
                             " --agents bfs,qf-dino --seed 3 --out " + quoted(runs),
                         dir_->path);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    std::map<std::string, int> logged;  // path length per agent in the run's log
    for (const Episode& e : readEpisodeFile(runs / "episodes.jsonl").episodes)
        if (e.challenge == id) logged[e.agent] = int(e.path.size());
    ASSERT_EQ(logged.size(), 2u);
    r = view("run\ntimeline 1\nscreenshot " + path("replay.png").string() + "\ntimeline 0\n",
             "--runs " + quoted(runs) + " --challenge " + id);
    ASSERT_EQ(r.exitCode, 0) << r.err << r.out;
    EXPECT_TRUE(fs::exists(path("replay.png")));
    const std::regex end("step ([0-9]+) of \\1:");
    std::smatch m;
    ASSERT_TRUE(std::regex_search(r.out, m, end)) << r.out;
    EXPECT_EQ(pathPoints(r.out, std::stoi(m[1])), logged) << "the end of the log is drawn";
    const auto zero = pathPoints(r.out, 0), one = pathPoints(r.out, 1);
    ASSERT_EQ(zero.size(), 2u) << r.out;
    EXPECT_EQ(zero.at("bfs"), 1) << "step 0 shows the start only";
    EXPECT_EQ(zero.at("qf-dino"), 1);
    EXPECT_GT(one.at("bfs"), 1) << r.out;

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

// "Run these live" re-runs the replayed agents with the run's seed (and tau): the live decisions
// are the logged ones, the random agent's included.
TEST_F(StudioAgents, TheReplayedAgentsRunLiveWithTheRunsSeedAndDecideTheSame) {
    const fs::path runs = path("runs_live");
    const std::string id = longChallenge();
    ChallengeSet single = readChallenges(path("c.json"));
    std::erase_if(single.challenges, [&](const Challenge& c) { return c.id != id; });
    writeChallenges(path("one_live.json"), single);
    CliResult r =
        runCli("search --data " + data() + " --challenges " + quoted(path("one_live.json")) +
                   " --agents random,bfs,qf-dino --seed 7 --out " + quoted(runs),
               dir_->path);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    std::map<std::string, int> logged;
    for (const Episode& e : readEpisodeFile(runs / "episodes.jsonl").episodes)
        logged[e.agent] = int(e.path.size());
    ASSERT_EQ(logged.size(), 3u);
    // The picker's choice (every agent of the run is offered), then live, then to the end.
    r = view("agents random,qf-dino\nlive\nrun\n", "--runs " + quoted(runs) + " --challenge " + id);
    ASSERT_EQ(r.exitCode, 0) << r.err << r.out;
    EXPECT_NE(r.out.find("seed 7"), std::string::npos) << r.out;
    const std::regex end("step ([0-9]+) of \\1:");
    std::string last;
    for (auto it = std::sregex_iterator(r.out.begin(), r.out.end(), end);
         it != std::sregex_iterator(); ++it)
        last = (*it)[1];
    ASSERT_FALSE(last.empty()) << r.out;
    const std::map<std::string, int> live = pathPoints(r.out, std::stoi(last));
    EXPECT_EQ(live, (std::map<std::string, int>{{"random", logged.at("random")},
                                                {"qf-dino", logged.at("qf-dino")}}))
        << r.out;
    r = view("seed 3\n", "--runs " + quoted(runs) + " --challenge " + id);
    EXPECT_NE(r.exitCode, 0);
    EXPECT_NE(r.err.find("go live first"), std::string::npos) << r.err;
    r = view("agents random\nlive\n", "--runs " + quoted(runs) + " --challenge " + id);
    EXPECT_NE(r.exitCode, 0);
    EXPECT_NE(r.err.find("2 to 4 different agents"), std::string::npos) << r.err;
}
