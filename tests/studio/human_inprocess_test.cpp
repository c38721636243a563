// The human-baseline mode in-process on the tiny SynthHouse world (one building per split, merged
// into one challenge file so that three buildings can be assigned): the practice's building, the
// view a resumed session is left at, zoom towards the cursor and the line that says how the last
// challenge ended, read from the mode's state (app/studio/human_state.h) and the rendered pixels.
// The command line's part (kill -9 and resume, a real window, human-export and report) stays in
// tests/app/human_studio_test.cpp.
#include <gtest/gtest.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <opencv2/core.hpp>
#include <set>

#include "app/studio/human_mode.h"
#include "app/studio/human_state.h"
#include "app/studio/studio.h"
#include "app/studio/studio_script.h"
#include "core/search/challenge_io.h"
#include "core/search/human_assign.h"
#include "core/search/search_world.h"
#include "run_cli.h"

using namespace proreff;
using namespace proreff::app;
using namespace proreff::test;
namespace fs = std::filesystem;

namespace {

class HumanInProcess : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        dir_ = new TempDir("human_inprocess");
        makeTinyWorld(data(), dir_->path);
        if (HasFatalFailure()) return;
        ChallengeSet all;
        for (const char* split : {"train", "val", "test"}) {
            const fs::path c = dir_->path / (std::string(split) + ".json");
            const CliResult r = runCli("challenges --data " + quoted(data()) + " --split " + split +
                                           " --seed 2 --out " + quoted(c),
                                       dir_->path);
            ASSERT_EQ(r.exitCode, 0) << r.err;
            for (const Challenge& ch : readChallenges(c).challenges) all.challenges.push_back(ch);
        }
        writeChallenges(challenges(), all);
    }
    static void TearDownTestSuite() {
        delete dir_;
        dir_ = nullptr;
    }
    void TearDown() override { studio_.reset(); }

    static fs::path data() { return dir_->path / "data"; }
    static fs::path challenges() { return dir_->path / "c.json"; }

    /// A headless studio in the human mode (640 x 400) for `participant`, whose session lives in
    /// its own folder; the study's first job (resuming a session) settled.
    Studio& open(const std::string& participant, int count = 3, const fs::path& practice = {}) {
        studio_.reset();  // one studio (and its session lock) at a time
        StudioOptions o;
        o.data = data();
        o.challenges = challenges();
        o.human = true;
        o.participant = participant;
        o.sessions = dir_->path / ("sessions_" + participant);
        o.count = count;
        o.seed = 4;
        o.practice = practice;
        o.width = 640;
        o.height = 400;
        studio_ = std::make_unique<Studio>(o, /*headless=*/true);
        studio_->settle();
        return *studio_;
    }
    void run(const std::string& line) { runScriptLine(*studio_, line); }
    const HumanState& human() { return studio_->human().state(); }

    static TempDir* dir_;
    std::unique_ptr<Studio> studio_;
};

TempDir* HumanInProcess::dir_ = nullptr;

/// The rectangle the panorama was drawn in during the last frame.
cv::Rect panoramaBox(const Studio& s) {
    for (const UiBox& b : s.uiBoxes())
        if (b.name == "view: panorama")
            return cv::Rect(int(std::ceil(b.rect.x)), int(std::ceil(b.rect.y)), int(b.rect.w) - 1,
                            int(b.rect.h) - 1);
    return {};
}

/// One frame with the mouse at `at` (window pixels), its left button `down` and `wheel` notches.
cv::Mat frameWithMouse(Studio& s, ImVec2 at, bool down, float wheel = 0) {
    ImGuiIO& io = ImGui::GetIO();  // the studio's context: the only one alive
    io.MousePos = at;
    io.MouseDown[0] = down;
    io.MouseWheel = wheel;
    return s.render(1);
}

/// A click (press and release, no drag) at `at`: on the panorama away from a marker, it aims.
void click(Studio& s, ImVec2 at) {
    frameWithMouse(s, at, false);
    frameWithMouse(s, at, true);
    frameWithMouse(s, at, false);
}

double degreesBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)) * 180.0 /
           std::numbers::pi;
}

Eigen::Vector3d viewCentre(const HumanState& h) {
    const double a = h.yaw * std::numbers::pi / 180, p = h.pitch * std::numbers::pi / 180;
    return {std::cos(p) * std::cos(a), std::cos(p) * std::sin(a), std::sin(p)};
}

// A session reopened after the studio closed shows the view it was left at (the last logged
// look), not the default direction.
TEST_F(HumanInProcess, ResumeRestoresTheViewDirection) {
    cv::Mat turned;
    std::string at;
    {
        Studio& s = open("v1");
        run("begin-study");
        run("look 120 0");
        EXPECT_DOUBLE_EQ(human().yaw, 120.0);
        at = human().view.viewpoint;
        turned = s.render(2).clone();
    }
    Studio& s = open("v1");  // resumes the session: no instructions again
    EXPECT_EQ(human().phase, HumanPhase::Study);
    EXPECT_EQ(human().view.viewpoint, at);
    EXPECT_NEAR(human().yaw, 120.0, 1e-6) << "the resumed view is not the one left";
    EXPECT_NEAR(human().pitch, 0.0, 1e-6);
    const cv::Mat resumed = s.render(2).clone();
    const cv::Rect band = panoramaBox(s);
    ASSERT_GT(band.area(), 1000);
    ASSERT_EQ(turned.size(), resumed.size());
    run("look 0 0");
    const cv::Mat ahead = s.render(2);
    const double same = cv::norm(turned(band), resumed(band), cv::NORM_L1) / double(band.area());
    const double other = cv::norm(turned(band), ahead(band), cv::NORM_L1) / double(band.area());
    EXPECT_LT(same, 1.0) << "the resumed panorama differs from the one left";
    EXPECT_GT(other, 10.0) << "turning the view changes nothing: the test cannot tell";
}

// The practice never shows a study building (issue 25): with every building of the file
// assigned it is refused, naming --practice; with one left over it is that one; a --practice file
// whose challenges all lie in assigned buildings is refused too, naming it.
TEST_F(HumanInProcess, ThePracticeIsNeverInAStudyBuilding) {
    const ChallengeSet set = readChallenges(challenges());
    std::set<std::string> scans;
    for (const Challenge& c : set.challenges) scans.insert(c.scan);
    const int all = int(scans.size());
    ASSERT_GE(all, 2);
    const auto refusal = [&] {
        try {
            run("practice");
        } catch (const std::exception& e) {
            return std::string(e.what());
        }
        return std::string("(no refusal)");
    };

    open("pa", all);
    std::string why = refusal();
    EXPECT_NE(why.find("no practice building"), std::string::npos) << why;
    EXPECT_NE(why.find("--practice FILE"), std::string::npos) << why;
    EXPECT_EQ(human().phase, HumanPhase::Instructions);

    open("pb", all - 1);
    std::set<std::string> assigned;
    for (const Challenge& c : assignChallenges(set.challenges, "pb", all - 1, 4))
        assigned.insert(c.scan);
    run("practice");
    EXPECT_EQ(human().phase, HumanPhase::Practice);
    const std::string scan = human().practiceChallenge.scan;
    EXPECT_TRUE(scans.count(scan)) << scan;
    EXPECT_FALSE(assigned.count(scan)) << "the practice is in study building " << scan;
    EXPECT_TRUE(human().view.practice);
    EXPECT_EQ(human().view.scan, scan) << "the shown house is not the practice's";
    EXPECT_FALSE(fs::exists(dir_->path / "sessions_pb" / "pb.jsonl"))
        << "the practice wrote to the session";

    const fs::path own = dir_->path / "own_practice.json";
    ChallengeSet one;
    one.challenges.push_back(
        *std::find_if(set.challenges.begin(), set.challenges.end(),
                      [&](const Challenge& c) { return assigned.count(c.scan) > 0; }));
    writeChallenges(own, one);
    open("pb", all - 1, own);
    why = refusal();
    EXPECT_NE(why.find(own.string()), std::string::npos) << why;
    EXPECT_EQ(human().phase, HumanPhase::Instructions);
}

// The wheel zooms towards the cursor (issue 25): the world direction under the cursor stays under
// it, in and out, while the view's centre moves towards it. The direction under the cursor is
// where a click there aims. A zoom about the view's centre would move it by degrees.
TEST_F(HumanInProcess, TheWheelZoomsTowardsTheCursor) {
    Studio& s = open("z1");
    run("begin-study");
    s.render(2);
    const cv::Rect box = panoramaBox(s);
    ASSERT_GT(box.area(), 1000);
    // Up and right of the centre: above the horizon, away from the markers on the floor.
    const ImVec2 cursor(float(box.x + 0.8 * box.width), float(box.y + 0.2 * box.height));
    const auto aimed = [&] {
        click(s, cursor);
        EXPECT_TRUE(human().aim.has_value()) << "the click did not aim";
        return human().aim ? human().panorama.directionOf(human().aim->x(), human().aim->y())
                           : Eigen::Vector3d::Zero().eval();
    };
    const Eigen::Vector3d before = aimed();
    const Eigen::Vector3d centreBefore = viewCentre(human());
    EXPECT_DOUBLE_EQ(human().zoom, 1.0);

    frameWithMouse(s, cursor, false, 3.f);  // three notches in
    EXPECT_NEAR(human().zoom, std::pow(1.15, 3), 1e-9);
    const Eigen::Vector3d in = aimed();
    EXPECT_LT(degreesBetween(before, in), 0.3) << "the direction under the cursor moved";
    // The centre moved towards the cursor, by what keeps it there: about (1 - 1/zoom) of their
    // angle. A zoom about the centre leaves it (and so moves what the cursor shows by as much).
    const Eigen::Vector3d centreIn = viewCentre(human());
    const double apart = degreesBetween(centreBefore, before);
    ASSERT_GT(apart, 10.0) << "the cursor is too near the centre: the test cannot tell";
    EXPECT_GT(degreesBetween(centreBefore, centreIn), 0.15 * apart);
    EXPECT_LT(degreesBetween(centreIn, before), degreesBetween(centreBefore, before));

    frameWithMouse(s, cursor, false, -1.f);  // one notch out
    EXPECT_NEAR(human().zoom, std::pow(1.15, 2), 1e-9);
    EXPECT_LT(degreesBetween(before, aimed()), 0.3) << "zooming out moved it";
}

// After "I found it" and after giving up, the next challenge says how the last one ended: the
// challenge, what the participant declared and whether the object was reached; drawn in its
// colour above the panorama.
TEST_F(HumanInProcess, TheNextChallengeSaysHowTheLastOneEnded) {
    const ChallengeSet set = readChallenges(challenges());
    const std::vector<Challenge> played = assignChallenges(set.challenges, "f1", 3, 4);
    ASSERT_EQ(played.size(), 3u);
    Studio& s = open("f1");
    run("begin-study");
    // Light blue text (the line's colour) above the panorama.
    const auto lineColourPixels = [&] {
        const cv::Mat px = s.render(2);
        const cv::Rect box = panoramaBox(s);
        int n = 0;
        for (int y = 0; y < box.y; ++y)
            for (int x = 0; x < px.cols; ++x) {
                const cv::Vec3b c = px.at<cv::Vec3b>(y, x);
                n += std::abs(c[0] - 140) + std::abs(c[1] - 217) + std::abs(c[2] - 255) < 60;
            }
        return n;
    };
    ASSERT_EQ(human().view.index, 0);
    EXPECT_EQ(lastChallengeLine(human()), "");
    EXPECT_LT(lineColourPixels(), 5) << "a line in the first challenge";

    // The first: along the shortest path to a goal, then "I found it".
    SearchWorldOptions options;
    options.encoders = {"synth-dino"};
    options.goals = false;
    const SearchWorld world(data(), played[0].scan, options);
    const NavGraph& g = world.graph();
    const std::vector<int> path =
        g.shortestPath(g.nodeOf(played[0].start), g.nodeOf(played[0].goals[0]));
    for (size_t i = 1; i < path.size(); ++i) run("move-to " + g.id(path[i]));
    run("found 30 -10");
    ASSERT_EQ(human().view.index, 1);
    std::string line = lastChallengeLine(human());
    EXPECT_NE(line.find(played[0].id), std::string::npos) << line;
    EXPECT_NE(line.find("declared found"), std::string::npos) << line;
    EXPECT_NE(line.find("reached the object"), std::string::npos) << line;
    EXPECT_EQ(line.find("gave up"), std::string::npos) << line;
    EXPECT_GT(lineColourPixels(), 30) << "the line is not drawn";

    // The second: given up at once.
    run("give-up");
    ASSERT_EQ(human().view.index, 2);
    line = lastChallengeLine(human());
    EXPECT_NE(line.find(played[1].id), std::string::npos) << line;
    EXPECT_NE(line.find("gave up"), std::string::npos) << line;
    EXPECT_NE(line.find("not reached"), std::string::npos) << line;
    EXPECT_EQ(line.find("declared found"), std::string::npos) << line;
    EXPECT_GT(lineColourPixels(), 30) << "the line is not drawn";
}

}  // namespace
