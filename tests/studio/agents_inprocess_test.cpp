// The agents mode in-process on the tiny SynthHouse world: it opens its challenge's building and
// world off the UI thread, its colourings give one quantity per agent, and a colour range set in
// the mode outlives the tracks when another challenge opens.
#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include "app/studio/agents_mode.h"
#include "app/studio/studio.h"
#include "app/studio/studio_script.h"
#include "core/search/challenge_io.h"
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
    }
    static void TearDownTestSuite() {
        delete dir_;
        dir_ = nullptr;
    }
    void run(const std::string& line) { runScriptLine(*studio_, line); }
    /// A studio on the tiny world's challenges with qf-dino and bfs (480 x 320, headless); its
    /// building and world still loading.
    Studio& open() {
        StudioOptions o;
        o.data = dir_->path / "data";
        o.challenges = dir_->path / "c.json";
        o.agents = {"qf-dino", "bfs"};
        o.width = 480;
        o.height = 320;
        studio_ = std::make_unique<Studio>(o, true);
        return *studio_;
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
