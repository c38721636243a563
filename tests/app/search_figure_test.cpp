// proreff figures --challenges (the agent-path figure) and the later `search` flags, on the tiny
// world with a random-weight field.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "core/search/challenge_io.h"
#include "core/viz/image_ops.h"
#include "run_cli.h"

using namespace proreff;
using namespace proreff::test;
namespace fs = std::filesystem;

namespace {

class SearchFigure : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        dir_ = new TempDir("search_figure");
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
    static std::string common() {
        return "--data " + quoted(path("data")) + " --challenges " + quoted(path("c.json"));
    }
    static TempDir* dir_;
};

TempDir* SearchFigure::dir_ = nullptr;

/// Pixels within 40 (per channel) of an RGB colour in [0, 1].
int pixelsNear(const cv::Mat& rgb, const std::vector<float>& c) {
    int n = 0;
    for (int y = 0; y < rgb.rows; ++y)
        for (int x = 0; x < rgb.cols; ++x) {
            const cv::Vec3b p = rgb.at<cv::Vec3b>(y, x);
            bool near = true;
            for (int k = 0; k < 3; ++k) near = near && std::abs(p[k] - 255.f * c[size_t(k)]) < 40;
            n += near;
        }
    return n;
}

}  // namespace

TEST_F(SearchFigure, PathFigureIsWrittenWithBothPaths) {
    const ChallengeSet set = readChallenges(path("c.json"));
    ASSERT_FALSE(set.challenges.empty());
    const std::string id = set.challenges.front().id;
    const fs::path out = path("fig");
    const CliResult r = runCli("figures " + common() + " --challenge " + id + " --model " +
                                   quoted(path("field.safetensors")) + " --out " + quoted(out),
                               dir_->path);
    ASSERT_EQ(r.exitCode, 0) << r.err << r.out;
    EXPECT_NE(r.out.find("qf-dino:"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("proreff:"), std::string::npos) << r.out;
    const fs::path file = out / ("search_paths_" + id + ".png");
    ASSERT_TRUE(fs::exists(file)) << r.out;
    const cv::Mat image = readPng(file.string());
    ASSERT_GT(image.cols, 1000);
    cv::Scalar mean, stddev;
    cv::meanStdDev(image, mean, stddev);
    EXPECT_GT(stddev[0] + stddev[1] + stddev[2], 30.0) << "a blank figure";
    // The left top panel (a) holds both path colours (the legend swatches alone are < 300 px).
    const cv::Mat panelA = image(cv::Rect(0, 0, 640, 540));
    EXPECT_GT(pixelsNear(panelA, {1.f, 0.5f, 0.f}), 30);
    EXPECT_GT(pixelsNear(panelA, {0.f, 0.35f, 1.f}), 30);

    const CliResult bad = runCli("figures " + common() + " --challenge nope --model " +
                                     quoted(path("field.safetensors")) + " --out " + quoted(out),
                                 dir_->path);
    EXPECT_NE(bad.exitCode, 0);
    EXPECT_NE(bad.err.find(id), std::string::npos) << bad.err;
}

TEST_F(SearchFigure, SearchFlagsReachTheParams) {
    const fs::path runs = path("runs");
    const CliResult r = runCli("search " + common() +
                                   " --agents bfs --cluster-sample-cap 512 --cluster-iterations 7 "
                                   "--cluster-tolerance 0.02 --warm-start false --camera-height "
                                   "1.4 --floor-slack 0.2 --threads 2 --out " +
                                   quoted(runs),
                               dir_->path);
    ASSERT_EQ(r.exitCode, 0) << r.err << r.out;
    EXPECT_NE(r.out.find("2 in parallel, 1 agent threads each"), std::string::npos) << r.out;
    const auto run = nlohmann::json::parse(slurpFile(runs / "run.json"));
    EXPECT_EQ(run.at("cluster_sample_cap").get<size_t>(), 512u);
    EXPECT_EQ(run.at("cluster_iterations").get<int>(), 7);
    EXPECT_DOUBLE_EQ(run.at("cluster_tolerance").get<double>(), 0.02);
    EXPECT_FALSE(run.at("warm_start").get<bool>());
    EXPECT_DOUBLE_EQ(run.at("camera_height").get<double>(), 1.4);
    EXPECT_DOUBLE_EQ(run.at("floor_slack").get<double>(), 0.2);

    // One episode at a time: the agents keep every thread.
    const CliResult one =
        runCli("search " + common() + " --agents bfs --threads 1 --out " + quoted(path("runs1")),
               dir_->path);
    ASSERT_EQ(one.exitCode, 0) << one.err;
    EXPECT_NE(one.out.find("1 in parallel, all agent threads each"), std::string::npos) << one.out;

    // A run folder from before a setting existed resumes when it has its default.
    auto old = nlohmann::json::parse(slurpFile(path("runs1") / "run.json"));
    old.erase("floor_slack");
    std::ofstream(path("runs1") / "run.json") << old.dump();
    const CliResult again =
        runCli("search " + common() + " --agents bfs --threads 1 --out " + quoted(path("runs1")),
               dir_->path);
    EXPECT_EQ(again.exitCode, 0) << again.err;
    const CliResult changed =
        runCli("search " + common() + " --agents bfs --threads 1 --floor-slack 0.25 --out " +
                   quoted(path("runs1")),
               dir_->path);
    EXPECT_NE(changed.exitCode, 0);
    EXPECT_NE(changed.err.find("floor_slack"), std::string::npos) << changed.err;
}
