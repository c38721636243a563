// The agents mode in-process on the tiny SynthHouse world: it opens its challenge's building and
// world off the UI thread, its colourings give one quantity per agent, a colour range set in the
// mode outlives the tracks when another challenge opens, the script actions step, scrub, replay
// and go live through the session (agents_session.h), and what they show is drawn.
#include <gtest/gtest.h>

#include <map>
#include <opencv2/core.hpp>

#include "app/studio/agents_mode.h"
#include "app/studio/studio.h"
#include "app/studio/studio_script.h"
#include "core/errors.h"
#include "core/search/challenge_io.h"
#include "core/search/episode_io.h"
#include "core/search/episode_replay.h"
#include "run_cli.h"

using namespace proreff;
using namespace proreff::app;
using namespace proreff::test;
namespace fs = std::filesystem;

namespace {

class AgentsInProcess : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        dir_ = new TempDir("agents_inprocess");
        makeTinyWorld(dir_->path / "data", dir_->path);
        if (HasFatalFailure()) return;
        makeTinyChallenges(dir_->path / "data", dir_->path / "c.json", dir_->path);
        if (HasFatalFailure()) return;
        writeRandomField(dir_->path / "field.safetensors");
        ChallengeSet one = readChallenges(dir_->path / "c.json");
        const std::string id = longChallenge();
        std::erase_if(one.challenges, [&](const Challenge& c) { return c.id != id; });
        writeChallenges(dir_->path / "one.json", one);
        const CliResult r =
            runCli("search --data " + quoted(dir_->path / "data") + " --challenges " +
                       quoted(dir_->path / "one.json") +
                       " --agents random,bfs,qf-dino --seed 7 --out " + quoted(dir_->path / "runs"),
                   dir_->path);
        ASSERT_EQ(r.exitCode, 0) << r.err;
    }
    /// The first challenge on another floor (several decisions for qf-dino), else the last.
    static std::string longChallenge() {
        const ChallengeSet set = readChallenges(dir_->path / "c.json");
        for (const Challenge& c : set.challenges)
            if (c.multiFloor) return c.id;
        return set.challenges.back().id;
    }
    static void TearDownTestSuite() {
        delete dir_;
        dir_ = nullptr;
    }
    void run(const std::string& line) { runScriptLine(*studio_, line); }
    /// The tiny world's data folder at width x height (headless).
    static StudioOptions options(int width, int height) {
        StudioOptions o;
        o.data = dir_->path / "data";
        o.width = width;
        o.height = height;
        return o;
    }
    Studio& start(const StudioOptions& o, bool settle) {
        studio_.reset();
        studio_ = std::make_unique<Studio>(o, true);
        if (settle) studio_->settle();
        return *studio_;
    }
    /// A studio on the tiny world's challenges with qf-dino and bfs (480 x 320); its building
    /// and world still loading.
    Studio& open() {
        StudioOptions o = options(480, 320);
        o.challenges = dir_->path / "c.json";
        o.agents = {"qf-dino", "bfs"};
        return start(o, false);
    }
    /// A studio (640 x 360) on the long challenge with proreff (a random field) and qf-dino,
    /// settled.
    Studio& openProreff() {
        StudioOptions o = options(640, 360);
        o.challenges = dir_->path / "c.json";
        o.challenge = longChallenge();
        o.agents = {"proreff", "qf-dino"};
        o.model = dir_->path / "field.safetensors";
        return start(o, true);
    }
    /// A studio replaying the run folder on the long challenge, settled.
    Studio& openReplay() {
        StudioOptions o = options(640, 360);
        o.runs = dir_->path / "runs";
        o.challenge = longChallenge();
        return start(o, true);
    }
    /// Per shown agent, the viewpoints of its path drawn at the timeline.
    static std::map<std::string, size_t> pathsShown(const AgentsMode& m) {
        std::map<std::string, size_t> out;
        for (const AgentRun& r : m.tracks())
            out[r.name] = pathPrefix(r.episode(), m.timeline()).size();
        return out;
    }
    static std::map<std::string, Episode> logged() {
        std::map<std::string, Episode> out;
        for (Episode& e : readEpisodeFile(dir_->path / "runs" / "episodes.jsonl").episodes)
            out[e.agent] = std::move(e);
        return out;
    }
    /// Pixels of a and b that differ by more than 20 in a channel.
    static int changed(const cv::Mat& a, const cv::Mat& b) {
        cv::Mat diff;
        cv::absdiff(a, b, diff);
        return cv::countNonZero(diff.reshape(1) > 20);
    }

    static TempDir* dir_;
    std::unique_ptr<Studio> studio_;
};

TempDir* AgentsInProcess::dir_ = nullptr;

TEST_F(AgentsInProcess, OpensOffTheUiThreadAndKeepsTheColourRange) {
    Studio& s = open();
    EXPECT_EQ(std::string(s.mode().name()), "agents");
    s.settle();  // its building and world were loading
    EXPECT_EQ(s.busyWith(), "");
    AgentsMode& m = s.agents();
    ASSERT_EQ(m.tracks().size(), 2u);
    ASSERT_NE(m.challenge(), nullptr);
    EXPECT_EQ(s.data().scan, m.challenge()->scan);
    EXPECT_EQ(s.viewports().size(), 2u);
    // The legend names every mark the views draw: each agent's colour, the start, the goals.
    const auto legend = m.legend();
    ASSERT_EQ(legend.size(), 4u);
    EXPECT_NE(legend[0].text.find("qf-dino"), std::string::npos) << legend[0].text;
    EXPECT_NE(legend[1].text.find("bfs"), std::string::npos) << legend[1].text;
    EXPECT_NE(legend[0].color, legend[1].color);
    EXPECT_NE(legend[2].text.find("start"), std::string::npos);
    EXPECT_NE(legend[3].text.find("goal"), std::string::npos);
    EXPECT_TRUE(legend[2].disc && legend[3].disc && !legend[0].disc);

    run("range 0.1 0.3");  // every agent's view
    for (size_t i = 0; i < 2; ++i) {
        const PointQuantity* q = m.trackQuantity(s, i);
        ASSERT_NE(q, nullptr);
        EXPECT_EQ(q->scalars().size(), s.data().positions.size());
        EXPECT_FLOAT_EQ(q->range().lo, 0.1f);
        EXPECT_FLOAT_EQ(q->range().hi, 0.3f);
    }
    const ChallengeSet set = readChallenges(dir_->path / "c.json");
    ASSERT_GE(set.challenges.size(), 2u);
    const std::string other = set.challenges.back().id;
    run("challenge " + other);
    EXPECT_EQ(m.challenge()->id, other);
    EXPECT_EQ(s.data().scan, m.challenge()->scan);
    ASSERT_EQ(m.tracks().size(), 2u);
    EXPECT_FLOAT_EQ(m.trackQuantity(s, 1)->range().hi, 0.3f);  // new tracks, the same range

    run("color cells");
    EXPECT_EQ(std::string(s.coloring()->name()), "cells");
    const cv::Mat before = s.render().clone();
    run("step 1");
    for (size_t i = 0; i < 2; ++i) EXPECT_EQ(m.tracks()[i].episode().decisions.size(), 1u) << i;
    const cv::Mat after = s.render();
    ASSERT_EQ(before.size(), after.size());
    cv::Mat diff;
    cv::absdiff(before, after, diff);
    EXPECT_GT(cv::countNonZero(diff.reshape(1) > 30), 20) << "a step drew nothing new (paths)";
}

// "Show these" with agents of another encoder: their world (the CLIP cloud) loads off the UI
// thread; the shown agents keep drawing meanwhile, and the new ones come in when it is done.
TEST_F(AgentsInProcess, AgentsOfAnotherEncoderLoadOffTheUiThread) {
    Studio& s = open();
    s.settle();
    AgentsMode& m = s.agents();
    m.setAgents(s, {"qf-clip", "bfs"});  // not the script line: it would wait
    EXPECT_NE(s.busyWith().find("opening challenge"), std::string::npos)
        << "the CLIP world loaded on the UI thread: " << s.busyWith();
    EXPECT_FALSE(s.render().empty());  // frames go on meanwhile
    s.settle();
    EXPECT_EQ(s.busyWith(), "");
    ASSERT_EQ(m.tracks().size(), 2u);
    EXPECT_EQ(m.tracks()[0].name, "qf-clip");
    EXPECT_EQ(m.tracks()[1].name, "bfs");
    run("step 1");
    EXPECT_EQ(m.tracks()[0].episode().decisions.size(), 1u);
    m.setAgents(s, {"qf-clip", "dfs"});  // the same world: the tracks change at once
    EXPECT_EQ(s.busyWith(), "");
    EXPECT_EQ(m.tracks()[1].name, "dfs");
}

}  // namespace

TEST_F(AgentsInProcess, ProreffAndQfDinoStepSideBySideAndTheTimelineScrubsBack) {
    Studio& s = openProreff();
    AgentsMode& m = s.agents();
    run("step 3");
    const int after3 = m.timeline();
    EXPECT_EQ(after3, m.maxStep());
    ASSERT_GE(after3, 2) << "an agent should take at least two decisions: " << m.summary();
    ASSERT_LE(after3, 3);
    const auto full = pathsShown(m);
    EXPECT_EQ(full.size(), 2u);
    EXPECT_TRUE(full.count("proreff") && full.count("qf-dino")) << m.summary();
    const cv::Mat img = s.render().clone();
    EXPECT_EQ(img.cols, 640);
    EXPECT_EQ(img.rows, 360);
    run("timeline 1");
    EXPECT_EQ(m.timeline(), 1);
    const auto one = pathsShown(m);
    int fewer = 0;
    for (const auto& [agent, n] : one) {
        EXPECT_LE(n, full.at(agent)) << agent;
        fewer += n < full.at(agent);
    }
    EXPECT_GE(fewer, 1) << "timeline 1 should draw fewer path points than step " << after3;
    EXPECT_GT(changed(img, s.render()), 50) << "scrubbing changed no pixels";
}

TEST_F(AgentsInProcess, BackgroundStepsKeepDrawingAndEndWhereBlockingStepsDo) {
    openProreff();
    run("step 3");
    const int steps = studio_->agents().timeline();
    const auto blocking = pathsShown(studio_->agents());
    ASSERT_GE(steps, 2);
    Studio& s = openProreff();
    AgentsMode& m = s.agents();
    m.step(s, 3, false);  // as the Step button: on the worker, the frames draw the copies
    EXPECT_TRUE(m.busy());
    EXPECT_NE(s.busyWith().find("agents deciding"), std::string::npos) << s.busyWith();
    EXPECT_FALSE(s.render(4).empty());
    run("wait");
    EXPECT_FALSE(m.busy());
    EXPECT_EQ(m.timeline(), steps);
    EXPECT_EQ(pathsShown(m), blocking);
    try {
        run("step 2 later");
        ADD_FAILURE() << "step took 'later'";
    } catch (const std::exception& e) {
        EXPECT_NE(std::string(e.what()).find("expected 'background', got 'later'"),
                  std::string::npos)
            << e.what();
    }
}

TEST_F(AgentsInProcess, ARunFolderReplaysAndScrubsWithoutRunningAnAgent) {
    const auto log = logged();
    Studio& s = openReplay();
    AgentsMode& m = s.agents();
    EXPECT_TRUE(m.replaying());
    ASSERT_EQ(m.tracks().size(), 2u);
    for (const AgentRun& r : m.tracks()) EXPECT_EQ(r.live, nullptr) << r.name;
    run("ui off");
    const cv::Mat start = s.render().clone();
    run("run");
    EXPECT_EQ(m.timeline(), m.maxStep());
    for (const auto& [agent, n] : pathsShown(m))
        EXPECT_EQ(n, log.at(agent).path.size()) << agent << ": the end of the log is drawn";
    EXPECT_GT(changed(start, s.render()), 20) << "the logged paths drew nothing";
    run("timeline 0");
    for (const auto& [agent, n] : pathsShown(m)) EXPECT_EQ(n, 1u) << agent << ": the start only";
    run("timeline 1");
    for (const auto& [agent, n] : pathsShown(m))
        EXPECT_EQ(n, pathPrefix(log.at(agent), 1).size()) << agent;
    EXPECT_THROW(run("challenge nope"), std::exception);
    EXPECT_EQ(m.challenge()->id, longChallenge());
}

// "Run these live" through the script actions: the picked agents of the replay run live with the
// run's seed and end where the log does (agents_session_test.cpp compares every decision).
TEST_F(AgentsInProcess, TheReplayedAgentsRunLiveWithTheRunsSeedThroughTheActions) {
    const auto log = logged();
    Studio& s = openReplay();
    AgentsMode& m = s.agents();
    EXPECT_EQ(m.runAgents().size(), 3u);  // the picker offers every agent of the run
    try {
        run("seed 3");
        ADD_FAILURE() << "a replay took a seed";
    } catch (const std::exception& e) {
        EXPECT_NE(std::string(e.what()).find("go live first"), std::string::npos) << e.what();
    }
    run("agents random,qf-dino");
    run("live");
    EXPECT_FALSE(m.replaying());
    EXPECT_EQ(m.seed(), 7u);
    run("run");
    EXPECT_EQ(pathsShown(m),
              (std::map<std::string, size_t>{{"random", log.at("random").path.size()},
                                             {"qf-dino", log.at("qf-dino").path.size()}}))
        << m.summary();
    Studio& r = openReplay();
    run("agents random");
    try {
        run("live");
        ADD_FAILURE() << "one agent went live";
    } catch (const std::exception& e) {
        EXPECT_NE(std::string(e.what()).find("2 to 4 different agents"), std::string::npos)
            << e.what();
    }
    EXPECT_TRUE(r.agents().replaying());
}
