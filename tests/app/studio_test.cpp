// proreff view from the command line, on a hand-made data folder: script errors with file:line,
// the keyboard shortcuts and their screenshots, and a real window under Xvfb (the studio's state
// and pixels are checked in-process: tests/studio/studio_inprocess_test.cpp).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <regex>
#include <thread>

#include "run_cli.h"
#include "studio_world.h"

using namespace proreff;
using namespace proreff::test;
namespace fs = std::filesystem;

namespace {

class StudioView : public ::testing::Test {
  protected:
    void SetUp() override { world_ = makeStudioWorld(dir_.path / "data"); }

    /// Runs `proreff view` on the world with the script text; returns the result.
    CliResult view(const std::string& script, const std::string& extra = "") {
        const fs::path file = dir_.path / "script.txt";
        std::ofstream(file) << script;
        return runCli("view --data " + quoted(world_.root) + " --size 480x320 " + extra +
                          " --script " + quoted(file),
                      dir_.path);
    }

    fs::path out(const std::string& name) const { return dir_.path / name; }

    TempDir dir_{"studio"};
    StudioWorld world_;
};

cv::Mat readRgb(const fs::path& p) {
    cv::Mat bgr = cv::imread(p.string(), cv::IMREAD_COLOR);
    cv::Mat rgb;
    if (!bgr.empty()) cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
    return rgb;
}

TEST_F(StudioView, ScriptErrorsNameTheFileAndLine) {
    CliResult r = view("# a comment\nui off\nfrobnicate 3\n");
    EXPECT_NE(r.exitCode, 0);
    EXPECT_NE(r.err.find("script.txt:3"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("unknown action 'frobnicate'"), std::string::npos) << r.err;
    r = view("range 0.1\n");
    EXPECT_NE(r.exitCode, 0);
    EXPECT_NE(r.err.find("script.txt:1"), std::string::npos) << r.err;
    r = view("\nframes 1\nfloor 7\n");
    EXPECT_NE(r.exitCode, 0);
    EXPECT_NE(r.err.find("script.txt:3"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("floor 7"), std::string::npos) << r.err;
    r = view("query\n");
    EXPECT_NE(r.exitCode, 0);
    EXPECT_NE(r.err.find("script.txt:1"), std::string::npos) << r.err;
    // A folder given as the script is refused, not run as an empty script.
    r = runCli("view --data " + quoted(world_.root) + " --script " + quoted(dir_.path), dir_.path);
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("is a folder, not a script"), std::string::npos) << r.err;
}

TEST_F(StudioView, ARealWindowUnderXvfb) {
    if (!std::getenv("DISPLAY")) GTEST_SKIP() << "no DISPLAY (run under xvfb-run)";
    const CliResult r =
        view("frames 3\nquery kettle\nscreenshot " + out("window.png").string() + "\n",
             "--backend glfw");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const cv::Mat img = readRgb(out("window.png"));
    ASSERT_EQ(img.cols, 480);
    cv::Scalar mean, sd;
    cv::meanStdDev(img, mean, sd);
    EXPECT_GT(sd[0] + sd[1] + sd[2], 20.0) << "blank window screenshot";
}

}  // namespace

namespace {

/// The file a "wrote FILE" notice names (empty when there is none).
std::string wroteFile(const std::string& out) {
    const size_t at = out.rfind("wrote studio-");
    if (at == std::string::npos) return "";
    const size_t end = out.find('\n', at);
    return out.substr(at + 6, end - at - 6);
}

}  // namespace

// The shortcuts the help overlay lists are the ones the keys run: H shows the overlay (its
// pixels), P writes a screenshot, 4 colours by similarity, an unknown key is refused.
TEST_F(StudioView, ShortcutsShowTheHelpAndTakeAScreenshot) {
    CliResult r = view("query kettle\nscreenshot " + out("plain.png").string() + "\nkey h\n" +
                       "screenshot " + out("help.png").string() + "\nkey P\nframes 2\nkey 1\n");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const cv::Mat plain = readRgb(out("plain.png")), help = readRgb(out("help.png"));
    const cv::Rect middle(140, 100, 200, 120);
    cv::Mat diff;
    cv::absdiff(plain(middle), help(middle), diff);
    EXPECT_GT(cv::countNonZero(diff.reshape(1) > 30), 2000) << "no help overlay drawn";
    const std::string shot = wroteFile(r.out);
    ASSERT_FALSE(shot.empty()) << r.out;
    EXPECT_TRUE(fs::exists(shot)) << shot;
    EXPECT_EQ(readRgb(shot).cols, 480);
    fs::remove(shot);
    r = view("key Q\n");
    EXPECT_NE(r.exitCode, 0);
    EXPECT_NE(r.err.find("no shortcut 'Q'"), std::string::npos) << r.err;
}

// The P key in a real window (Xvfb, xdotool): the screenshot is written.
TEST_F(StudioView, ThePKeyInARealWindowWritesAScreenshot) {
    if (!std::getenv("DISPLAY")) GTEST_SKIP() << "no DISPLAY (run under xvfb-run)";
    if (std::system("command -v xdotool > /dev/null 2>&1") != 0) GTEST_SKIP() << "no xdotool";
    const DisplayLock display;
    const pid_t studio = spawnCli(
        "view --backend glfw --data " + quoted(world_.root) + " --size 480x320", dir_.path);
    ASSERT_TRUE(focusWindowOf(studio));
    std::string shot;
    for (int attempt = 0; attempt < 100 && shot.empty(); ++attempt) {
        if (attempt % 20 == 0)  // held over a frame: ImGui samples keys once a frame
            std::system("xdotool keydown p; sleep 0.15; xdotool keyup p");
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
        shot = wroteFile(slurpFile(dir_.path / "spawn_stdout.txt"));
    }
    kill(studio, SIGTERM);
    int status = 0;
    waitpid(studio, &status, 0);
    ASSERT_FALSE(shot.empty()) << slurpFile(dir_.path / "spawn_stdout.txt");
    EXPECT_TRUE(fs::exists(shot));
    fs::remove(shot);
}
