// Golden images of the fixed test scenes (160x128), plus "not blank" checks.
#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <opencv2/imgproc.hpp>

#include "core/geometry/view_math.h"
#include "core/viz/colorize.h"
#include "core/viz/image_ops.h"
#include "golden.h"
#include "golden_scenes.h"
#include "renderer/gl_context.h"
#include "renderer/line_renderer.h"
#include "renderer/point_renderer.h"
#include "renderer/render_target.h"
#include "renderer/scene_renderer.h"
#include "test_scenes.h"

namespace proreff {
namespace {

using test::kBad;
using test::kChannel;
using test::kMean;

class GoldenTest : public ::testing::Test {
  protected:
    void SetUp() override { ctx_ = createContext("osmesa", 16, 16); }
    std::unique_ptr<GlContext> ctx_;
};

TEST_F(GoldenTest, BoxSceneRgbDepthInstance) {
    const RigImages img = test::renderBoxScene();
    test::expectNotBlank(img.rgb, 20, 0.3);
    test::expectMatchesGolden("box_scene_rgb", img.rgb, kChannel, kMean, kBad);
    const cv::Mat depth = colorizeScalar(img.depth, 0.f, 8.f, "turbo");
    test::expectNotBlank(depth, 20, 0.3);
    test::expectMatchesGolden("box_scene_depth", depth, kChannel, kMean, kBad);
    const cv::Mat ids = colorizeInstances(img.instance);
    test::expectNotBlank(ids, 7, 0.3);
    test::expectMatchesGolden("box_scene_instance", ids, 0, 0.3, kBad);
}

TEST_F(GoldenTest, PointCloudWithColormap) {
    const cv::Mat img = test::renderPointCloud(PointPath::Auto);
    test::expectNotBlank(img, 20, 0.1);
    test::expectMatchesGolden("point_cloud_viridis", img, kChannel, kMean, kBad);
    // The GL_POINTS path gives the same picture.
    test::expectMatchesGolden("point_cloud_viridis", test::renderPointCloud(PointPath::GlPoints),
                              kChannel, kMean, 3 * kBad);
}

TEST_F(GoldenTest, GraphLinesAndMarkers) {
    const cv::Mat img = test::renderGraph();
    test::expectNotBlank(img, 5, 0.03);
    test::expectMatchesGolden("graph_lines", img, kChannel, kMean, kBad);
}

class GoldenHarness : public ::testing::Test {
  protected:
    void SetUp() override {
        dir_ = std::filesystem::temp_directory_path() /
               ("proreff_golden_" + std::to_string(::getpid()) + "_" +
                ::testing::UnitTest::GetInstance()->current_test_info()->name());
        std::filesystem::create_directories(dir_);
        image_ = cv::Mat(32, 40, CV_8UC3, cv::Scalar(10, 20, 30));
        cv::circle(image_, {20, 16}, 9, cv::Scalar(200, 100, 50), -1);
    }
    void TearDown() override { std::filesystem::remove_all(dir_); }
    // Runs the check and returns the failures it reported.
    std::vector<std::string> check(const cv::Mat& img, int channel, double mean, int bad) {
        ::testing::TestPartResultArray results;
        {
            ::testing::ScopedFakeTestPartResultReporter reporter(
                ::testing::ScopedFakeTestPartResultReporter::INTERCEPT_ONLY_CURRENT_THREAD,
                &results);
            test::expectMatchesGoldenIn(dir_.string(), "g", img, channel, mean, bad);
        }
        std::vector<std::string> messages;
        for (int i = 0; i < results.size(); ++i) {
            messages.emplace_back(results.GetTestPartResult(i).message());
        }
        return messages;
    }
    std::filesystem::path dir_;
    cv::Mat image_;
};

TEST_F(GoldenHarness, MissingReferenceFailsWithHowTo) {
    const auto failures = check(image_, 0, 0.0, 0);
    ASSERT_EQ(failures.size(), 1u);
    EXPECT_NE(failures[0].find("UPDATE_GOLDEN=1"), std::string::npos);
    EXPECT_TRUE(std::filesystem::exists(dir_ / "g.actual.png"));
}

TEST_F(GoldenHarness, MatchesItselfAndFlagsChangesWithDiffImages) {
    writePng((dir_ / "g.png").string(), image_);
    EXPECT_TRUE(check(image_, 0, 0.0, 0).empty());
    cv::Mat changed = image_.clone();
    changed.at<cv::Vec3b>(3, 3) = cv::Vec3b(255, 255, 255);
    EXPECT_TRUE(check(changed, 0, 1.0, 1).empty());  // one bad pixel allowed
    const auto failures = check(changed, 0, 1.0, 0);
    ASSERT_EQ(failures.size(), 1u);
    EXPECT_NE(failures[0].find("1 pixels differ"), std::string::npos) << failures[0];
    const cv::Mat diff = readPng((dir_ / "g.diff.png").string());
    EXPECT_EQ(diff.at<cv::Vec3b>(3, 3), cv::Vec3b(255, 255, 255));  // amplified, saturated
    EXPECT_EQ(diff.at<cv::Vec3b>(20, 20), cv::Vec3b(0, 0, 0));
    EXPECT_TRUE(std::filesystem::exists(dir_ / "g.actual.png"));
    // The mean threshold on its own.
    const cv::Mat shifted = image_ + cv::Scalar(2, 2, 2);
    EXPECT_FALSE(check(shifted, 5, 1.0, 0).empty());
    EXPECT_TRUE(check(shifted, 5, 2.5, 0).empty());
    // A size mismatch fails.
    EXPECT_FALSE(check(cv::Mat(10, 10, CV_8UC3, cv::Scalar(0)), 255, 255.0, 1000).empty());
}

TEST(NotBlank, FlagsUniformImages) {
    ::testing::TestPartResultArray results;
    {
        ::testing::ScopedFakeTestPartResultReporter reporter(
            ::testing::ScopedFakeTestPartResultReporter::INTERCEPT_ONLY_CURRENT_THREAD, &results);
        test::expectNotBlank(cv::Mat(20, 20, CV_8UC3, cv::Scalar(0, 0, 0)));
    }
    EXPECT_EQ(results.size(), 2);
}

}  // namespace
}  // namespace proreff
