// proreff view, headless and scripted, on a hand-made data folder: screenshots, the text-query
// heatmap against core similarity, picking, the fields' prediction side by side, script errors
// with file:line, and a real window under Xvfb.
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

#include "core/features/similarity.h"
#include "core/field/field_io.h"
#include "core/viz/colormap.h"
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

std::optional<Eigen::Vector2f> pixelOf(const std::string& stdoutText) {
    std::smatch m;
    static const std::regex re(R"(at pixel ([0-9.]+) ([0-9.]+))");
    if (!std::regex_search(stdoutText, m, re)) return std::nullopt;
    return Eigen::Vector2f(std::stof(m[1]), std::stof(m[2]));
}

long pickedIndex(const std::string& stdoutText) {
    std::smatch m;
    static const std::regex re(R"(picked point ([0-9]+))");
    return std::regex_search(stdoutText, m, re) ? std::stol(m[1]) : -1;
}

double colorDistance(const cv::Vec3b& a, const Eigen::Vector3f& b) {
    return (Eigen::Vector3f(a[0], a[1], a[2]) - 255.f * b).norm();
}

TEST_F(StudioView, KettleQueryChangesThePixelsAndItsPointsAreTheBrightest) {
    const CliResult r =
        view("ui off\ncolor pca\nscreenshot " + out("none.png").string() +
             "\nquery kettle\nrange 0 0.5\nscreenshot " + out("kettle.png").string() + "\n");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const cv::Mat none = readRgb(out("none.png")), kettle = readRgb(out("kettle.png"));
    ASSERT_EQ(kettle.cols, 480);
    ASSERT_EQ(kettle.rows, 320);
    ASSERT_EQ(none.size(), kettle.size());
    cv::Mat diff;
    cv::absdiff(none, kettle, diff);
    cv::cvtColor(diff, diff, cv::COLOR_RGB2GRAY);
    EXPECT_GT(cv::countNonZero(diff > 20), 2000) << "the heatmap did not change the image";

    // The studio's best point is core similarity's best, and it is a kettle point.
    const StoredFeatureCloud cloud(featureDir(world_.root, world_.scan, "synth-dino"));
    const auto s = cosineToQueryHalf(cloud.embeddings().data(), cloud.size(),
                                     createWorldEncoder("synth-dino")->encodeText("kettle"));
    const size_t best = size_t(std::max_element(s.begin(), s.end()) - s.begin());
    EXPECT_GE(best, world_.kettleBegin);
    EXPECT_LT(best, world_.kettleEnd);
    std::smatch m;
    ASSERT_TRUE(std::regex_search(r.out, m, std::regex(R"(query kettle: .* at point ([0-9]+))")))
        << r.out;
    EXPECT_EQ(std::stoul(m[1]), best);

    // Every pixel in the top colour of the map lies on the kettle, and the kettle shows it.
    // (ui off as the screenshot: with the panels on, the view starts beside their column)
    const CliResult where = view("ui off\npick-point " + std::to_string(best) + "\n");
    ASSERT_EQ(where.exitCode, 0) << where.err;
    const auto px = pixelOf(where.out);
    ASSERT_TRUE(px) << where.out;
    const Eigen::Vector3f top = colormap("viridis", 1.f);
    int bright = 0, far = 0;
    for (int y = 0; y < kettle.rows; ++y)
        for (int x = 0; x < kettle.cols; ++x) {
            if (colorDistance(kettle.at<cv::Vec3b>(y, x), top) > 30) continue;
            ++bright;
            far += (Eigen::Vector2f(float(x), float(y)) - *px).norm() > 30.f;
        }
    EXPECT_GT(bright, 20);
    EXPECT_EQ(far, 0) << "top-colour pixels away from the kettle";
}

TEST_F(StudioView, PickingTheProjectedMarkerReturnsIt) {
    const CliResult a = view("pick-point " + std::to_string(world_.marker) + "\n");
    ASSERT_EQ(a.exitCode, 0) << a.err;
    const auto px = pixelOf(a.out);
    ASSERT_TRUE(px) << a.out;
    const CliResult b = view("pick " + std::to_string(px->x()) + " " + std::to_string(px->y()) +
                             "\n" + "pick 2 2\n");
    ASSERT_EQ(b.exitCode, 0) << b.err;
    EXPECT_EQ(pickedIndex(b.out), long(world_.marker)) << b.out;
    EXPECT_NE(b.out.find("pick 2 2: no view there"), std::string::npos) << b.out;  // panels
    const CliResult c = view("ui off\npick 2 2\n");
    EXPECT_NE(c.out.find("pick 2 2: no point there"), std::string::npos) << c.out;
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

TEST_F(StudioView, TwoFieldsShowTheirPredictionSideBySide) {
    FieldFileInfo info;
    info.encoder = "synth-dino";
    saveField(out("a.safetensors"), FieldModel(768, 1), nullptr, info);
    saveField(out("b.safetensors"), FieldModel(768, 2), nullptr, info);
    const CliResult r =
        view("ui off\nradius 2\npick-point " + std::to_string(world_.kettleBegin) +
                 "\nscreenshot " + out("fields.png").string() + "\n",
             "--model " + quoted(out("a.safetensors")) + " --base " + quoted(out("b.safetensors")));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    size_t lines = 0;
    for (size_t at = r.out.find("predicted-vs-observed"); at != std::string::npos;
         at = r.out.find("predicted-vs-observed", at + 1))
        ++lines;
    EXPECT_EQ(lines, 2u) << r.out;
    const cv::Mat img = readRgb(out("fields.png"));
    ASSERT_EQ(img.cols, 480);
    const cv::Mat left = img(cv::Rect(0, 0, 238, 320)), right = img(cv::Rect(242, 0, 238, 320));
    cv::Mat diff;
    cv::absdiff(left, right, diff);
    EXPECT_GT(cv::countNonZero(diff.reshape(1) > 10), 100) << "two fields drew the same";
}

// The predictions run off the UI thread; a slider drag (several radii before the first result)
// coalesces: the last radius is the one computed and shown.
TEST_F(StudioView, ARadiusDragComputesTheLastValue) {
    FieldFileInfo info;
    info.encoder = "synth-dino";
    saveField(out("drag.safetensors"), FieldModel(768, 1), nullptr, info);
    const CliResult r = view(
        "ui off\npick-point " + std::to_string(world_.kettleBegin) + "\nradius 1 1.5 2.5 3.5\n",
        "--model " + quoted(out("drag.safetensors")));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("within 3.5 m"), std::string::npos) << r.out;
    for (const char* skipped : {"within 1.0 m", "within 1.5 m", "within 2.5 m"})
        EXPECT_EQ(r.out.find(skipped), std::string::npos) << skipped << " was computed:\n" << r.out;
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
