#include "core/viz/image_ops.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/errors.h"
#include "core/viz/colorize.h"
#include "core/viz/colormap.h"

namespace proreff {
namespace {

namespace fs = std::filesystem;

class ImageOps : public ::testing::Test {
  protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() /
               ("proreff_image_ops_" + std::to_string(::getpid()) + "_" +
                ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    fs::path dir_;
};

TEST_F(ImageOps, WritePngCreatesFoldersAndKeepsRgbOrder) {
    cv::Mat img(6, 9, CV_8UC3, cv::Scalar(255, 0, 0));  // red in RGB
    img.at<cv::Vec3b>(2, 3) = cv::Vec3b(1, 2, 3);
    const fs::path path = dir_ / "a" / "b" / "red.png";
    writePng(path.string(), img);
    ASSERT_TRUE(fs::exists(path));
    const cv::Mat bgr = cv::imread(path.string(), cv::IMREAD_COLOR);
    EXPECT_EQ(bgr.at<cv::Vec3b>(0, 0), cv::Vec3b(0, 0, 255));  // a real red PNG
    const cv::Mat back = readPng(path.string());
    const cv::Mat differs = back != img;
    EXPECT_EQ(cv::countNonZero(differs.reshape(1)), 0);
    // Nothing but the file is left behind (no temporary).
    EXPECT_EQ(std::distance(fs::directory_iterator(path.parent_path()), fs::directory_iterator{}),
              1);
}

TEST_F(ImageOps, WritePngHandlesGreyAnd16Bit) {
    cv::Mat grey(4, 4, CV_8UC1, cv::Scalar(77));
    writePng((dir_ / "g.png").string(), grey);
    EXPECT_EQ(readPng((dir_ / "g.png").string()).at<cv::Vec3b>(1, 1), cv::Vec3b(77, 77, 77));
    cv::Mat depth(4, 4, CV_16UC1, cv::Scalar(40000));
    writePng((dir_ / "d.png").string(), depth);
    const cv::Mat raw = cv::imread((dir_ / "d.png").string(), cv::IMREAD_UNCHANGED);
    ASSERT_EQ(raw.type(), CV_16UC1);
    EXPECT_EQ(raw.at<uint16_t>(2, 2), 40000);
}

TEST_F(ImageOps, BadInputGivesDataErrorNamingTheFile) {
    const std::string path = (dir_ / "x.png").string();
    try {
        writePng(path, cv::Mat(3, 3, CV_32FC1, cv::Scalar(0)));
        FAIL();
    } catch (const DataError& e) {
        EXPECT_EQ(e.path(), path);
    }
    EXPECT_THROW(writePng(path, cv::Mat()), DataError);
    try {
        readPng((dir_ / "missing.png").string());
        FAIL();
    } catch (const DataError& e) {
        EXPECT_NE(std::string(e.what()).find("missing.png"), std::string::npos);
    }
    fs::create_directories(dir_);
    std::FILE* f = std::fopen((dir_ / "junk.png").c_str(), "wb");
    std::fputs("not a png", f);
    std::fclose(f);
    EXPECT_THROW(readPng((dir_ / "junk.png").string()), DataError);
    // A folder where the file should go.
    fs::create_directories(dir_ / "taken.png");
    EXPECT_THROW(writePng((dir_ / "taken.png").string(), cv::Mat(2, 2, CV_8UC1)), DataError);
}

TEST(ImageCompose, SideBySidePadsAndPlaces) {
    const cv::Mat a(10, 20, CV_8UC3, cv::Scalar(255, 0, 0)), b(30, 5, CV_8UC1, cv::Scalar(9));
    const cv::Mat s = sideBySide({a, b}, 3);
    EXPECT_EQ(s.cols, 28);
    EXPECT_EQ(s.rows, 30);
    EXPECT_EQ(s.at<cv::Vec3b>(0, 0), cv::Vec3b(255, 0, 0));
    EXPECT_EQ(s.at<cv::Vec3b>(20, 0), cv::Vec3b(255, 255, 255));  // padding below a
    EXPECT_EQ(s.at<cv::Vec3b>(5, 21), cv::Vec3b(255, 255, 255));  // the gap
    EXPECT_EQ(s.at<cv::Vec3b>(29, 25), cv::Vec3b(9, 9, 9));
    EXPECT_TRUE(sideBySide({}).empty());
}

TEST(ImageCompose, WithTitleAddsAStripWithText) {
    const cv::Mat img(40, 120, CV_8UC3, cv::Scalar(0, 0, 0));
    const cv::Mat t = withTitle(img, "Similarity", 22);
    EXPECT_EQ(t.rows, 62);
    EXPECT_EQ(t.cols, 120);
    const cv::Mat strip = t(cv::Rect(0, 0, 120, 22));
    cv::Mat grey;
    cv::cvtColor(strip, grey, cv::COLOR_RGB2GRAY);
    EXPECT_GT(cv::countNonZero(grey < 128), 20);  // dark text
    EXPECT_EQ(t.at<cv::Vec3b>(61, 0), cv::Vec3b(0, 0, 0));
}

TEST(ImageCompose, ColorBarRunsTheMapWithTicks) {
    cv::Mat img(200, 120, CV_8UC3, cv::Scalar(255, 255, 255));
    drawColorBar(img, cv::Rect(10, 10, 16, 180), "magma", 0.f, 1.f, 5);
    auto lutPixel = [](int i) {
        const auto lut = colormapLut("magma");
        return cv::Vec3b(lut[i][0], lut[i][1], lut[i][2]);
    };
    // Rows 10..189, outlined: row 188 is one step above the minimum, row 11 one below the max.
    EXPECT_EQ(img.at<cv::Vec3b>(188, 18), lutPixel(1 * 255 / 179));
    EXPECT_EQ(img.at<cv::Vec3b>(11, 18), lutPixel(178 * 255 / 179));
    EXPECT_EQ(img.at<cv::Vec3b>(189, 18), cv::Vec3b(0, 0, 0));  // the outline
    cv::Mat labels;
    cv::cvtColor(img(cv::Rect(30, 0, 90, 200)), labels, cv::COLOR_RGB2GRAY);
    EXPECT_GT(cv::countNonZero(labels < 128), 50);  // tick labels to the right
    cv::Mat h(60, 200, CV_8UC3, cv::Scalar(255, 255, 255));
    drawColorBar(h, cv::Rect(10, 5, 180, 12), "viridis", -1.f, 1.f, 3);
    EXPECT_EQ(h.at<cv::Vec3b>(10, 11), [] {
        const auto l = colormapLut("viridis");
        return cv::Vec3b(l[1][0], l[1][1], l[1][2]);
    }());
    EXPECT_THROW(drawColorBar(h, cv::Rect(0, 0, 5, 5), "nope", 0, 1), UsageError);
    // A caption is written above the bar.
    cv::Mat c(200, 120, CV_8UC3, cv::Scalar(255, 255, 255));
    drawColorBar(c, cv::Rect(10, 40, 16, 150), "magma", 0.f, 1.f, 5, "cosine");
    cv::Mat above;
    cv::cvtColor(c(cv::Rect(8, 20, 100, 16)), above, cv::COLOR_RGB2GRAY);
    EXPECT_GT(cv::countNonZero(above < 128), 20);
    cv::Mat none(200, 120, CV_8UC3, cv::Scalar(255, 255, 255));
    drawColorBar(none, cv::Rect(10, 40, 16, 150), "magma", 0.f, 1.f, 5);
    cv::cvtColor(none(cv::Rect(8, 20, 100, 16)), above, cv::COLOR_RGB2GRAY);
    EXPECT_EQ(cv::countNonZero(above < 128), 0);
}

TEST(Colorize, ScalarsDepthAndInstances) {
    cv::Mat depth(2, 3, CV_32FC1, cv::Scalar(0));
    depth.at<float>(0, 1) = 5.f;
    depth.at<float>(0, 2) = 100.f;
    const cv::Mat c = colorizeScalar(depth, 0.f, 10.f, "viridis");
    EXPECT_EQ(c.at<cv::Vec3b>(0, 0), cv::Vec3b(0, 0, 0));
    const auto lut = colormapLut("viridis");
    EXPECT_EQ(c.at<cv::Vec3b>(0, 1), cv::Vec3b(lut[128][0], lut[128][1], lut[128][2]));
    EXPECT_EQ(c.at<cv::Vec3b>(0, 2), cv::Vec3b(lut[255][0], lut[255][1], lut[255][2]));
    cv::Mat ids(1, 3, CV_16UC1);
    ids.at<uint16_t>(0, 0) = 0;
    ids.at<uint16_t>(0, 1) = 1;
    ids.at<uint16_t>(0, 2) = 2;
    const cv::Mat ic = colorizeInstances(ids);
    EXPECT_EQ(ic.at<cv::Vec3b>(0, 0), cv::Vec3b(0, 0, 0));
    EXPECT_NE(ic.at<cv::Vec3b>(0, 1), ic.at<cv::Vec3b>(0, 2));
    EXPECT_EQ(ic.at<cv::Vec3b>(0, 1), instanceColor(1));
    for (uint16_t id = 1; id < 500; ++id) {
        const cv::Vec3b col = instanceColor(id);
        EXPECT_GE(col[0] + col[1] + col[2], 192) << id;
    }
    EXPECT_THROW(colorizeScalar(ids, 0, 1), UsageError);
    EXPECT_THROW(colorizeInstances(depth), UsageError);
}

}  // namespace
}  // namespace proreff
