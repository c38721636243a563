#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <opencv2/imgcodecs.hpp>

#include "core/matterport/images.h"
#include "matterport_test_util.h"

using namespace proreff;
using proreff::testing::expectDataError;
using proreff::testing::TempDir;

namespace {

void writeBytes(const std::filesystem::path& p, const std::string& bytes) {
    std::ofstream(p, std::ios::binary) << bytes;
}

std::string readBytes(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

size_t fileCount(const std::filesystem::path& dir) {
    return static_cast<size_t>(std::distance(std::filesystem::directory_iterator(dir),
                                             std::filesystem::directory_iterator()));
}

}  // namespace

TEST(MatterportImages, Paths) {
    const std::filesystem::path root = "/data";
    EXPECT_EQ(colorImagePath(root, "scanA", "p1", 2, 5).string(),
              "/data/scanA/undistorted_color_images/p1_i2_5.jpg");
    EXPECT_EQ(depthImagePath(root, "scanA", "p1", 0, 3).string(),
              "/data/scanA/undistorted_depth_images/p1_d0_3.png");
    EXPECT_EQ(instanceImagePath(root, "scanA", "p1", 1, 0).string(),
              "/data/scanA/synth_instance_images/p1_n1_0.png");
    EXPECT_EQ(cameraConfPath(root, "scanA").string(),
              "/data/scanA/undistorted_camera_parameters/scanA.conf");
    EXPECT_EQ(houseFilePath(root, "scanA").string(), "/data/scanA/house_segmentations/scanA.house");
}

TEST(MatterportImages, ColorRoundTripKeepsRgbOrder) {
    cv::Mat rgb(48, 64, CV_8UC3);
    for (int y = 0; y < rgb.rows; ++y)
        for (int x = 0; x < rgb.cols; ++x)
            rgb.at<cv::Vec3b>(y, x) = x < 32 ? cv::Vec3b(220, 30, 40) : cv::Vec3b(20, 60, 200);
    TempDir dir;
    const auto path = colorImagePath(dir.path(), "s", "p", 1, 2);
    writeColorImage(path, rgb, 100);
    EXPECT_EQ(fileCount(path.parent_path()), 1u);  // no temporary file left
    const cv::Mat back = readColorImage(path, {64, 48});
    ASSERT_EQ(back.type(), CV_8UC3);
    ASSERT_EQ(back.size(), rgb.size());
    const cv::Vec3b left = back.at<cv::Vec3b>(24, 8), right = back.at<cv::Vec3b>(24, 56);
    EXPECT_GT(left[0], 200);  // red stays in channel 0
    EXPECT_LT(left[2], 60);
    EXPECT_GT(right[2], 180);
    EXPECT_LT(right[0], 40);
    cv::Mat diff;
    cv::absdiff(back, rgb, diff);
    EXPECT_LT(cv::mean(diff)[0], 3.0);
    // The file on disk is a standard JPEG in BGR order for other tools.
    const cv::Mat bgr = cv::imread(path.string(), cv::IMREAD_COLOR);
    EXPECT_GT(bgr.at<cv::Vec3b>(24, 8)[2], 200);

    // Lower quality gives a smaller file.
    const auto low = dir.path() / "low.jpg";
    writeColorImage(low, rgb, 10);
    EXPECT_LT(std::filesystem::file_size(low), std::filesystem::file_size(path));
}

TEST(MatterportImages, DepthRoundTripQuantisesToQuarterMillimetres) {
    cv::Mat m(2, 5, CV_32FC1);
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float values[10] = {1.0f,  0.00025f, 2.00013f, 16.38f, 16.39f,
                              -1.0f, 0.0f,     nan,      1e9f,   3.14159f};
    for (int i = 0; i < 10; ++i) m.at<float>(i / 5, i % 5) = values[i];
    TempDir dir;
    const auto path = depthImagePath(dir.path(), "s", "p", 0, 0);
    writeDepthImage(path, m);
    // The raw file holds uint16 units of 0.25 mm.
    const cv::Mat raw = cv::imread(path.string(), cv::IMREAD_UNCHANGED);
    ASSERT_EQ(raw.type(), CV_16UC1);
    EXPECT_EQ(raw.at<uint16_t>(0, 0), 4000);
    EXPECT_EQ(raw.at<uint16_t>(0, 1), 1);
    EXPECT_EQ(raw.at<uint16_t>(0, 2), 8001);
    EXPECT_EQ(raw.at<uint16_t>(0, 3), 65520);
    EXPECT_EQ(raw.at<uint16_t>(0, 4), 0);                              // beyond 16.38 m
    for (int x = 0; x < 4; ++x) EXPECT_EQ(raw.at<uint16_t>(1, x), 0);  // <=0, NaN, huge
    EXPECT_EQ(raw.at<uint16_t>(1, 4), 12566);

    const cv::Mat back = readDepthImage(path, {5, 2});
    ASSERT_EQ(back.type(), CV_32FC1);
    EXPECT_FLOAT_EQ(back.at<float>(0, 0), 1.0f);
    EXPECT_FLOAT_EQ(back.at<float>(0, 1), 0.00025f);
    EXPECT_FLOAT_EQ(back.at<float>(0, 3), 16.38f);
    EXPECT_EQ(back.at<float>(0, 4), 0.0f);
    EXPECT_EQ(back.at<float>(1, 2), 0.0f);
    EXPECT_NEAR(back.at<float>(1, 4), 3.14159f, 0.000125f + 1e-6f);

    // Double input is accepted the same way.
    cv::Mat d;
    m.convertTo(d, CV_64F);
    writeDepthImage(dir.path() / "d64.png", d);
    const cv::Mat back64 = readDepthImage(dir.path() / "d64.png");
    EXPECT_EQ(cv::norm(back64, back, cv::NORM_INF), 0.0);
}

TEST(MatterportImages, InstanceRoundTripIsExact) {
    cv::Mat ids(17, 23, CV_16UC1);
    for (int y = 0; y < ids.rows; ++y)
        for (int x = 0; x < ids.cols; ++x)
            ids.at<uint16_t>(y, x) = uint16_t((y * 977 + x * 131) * 7);
    ids.at<uint16_t>(0, 0) = 65535;
    TempDir dir;
    const auto path = instanceImagePath(dir.path(), "s", "p", 2, 5);
    writeInstanceImage(path, ids);
    const cv::Mat back = readInstanceImage(path, {23, 17});
    ASSERT_EQ(back.type(), CV_16UC1);
    EXPECT_EQ(cv::norm(back, ids, cv::NORM_INF), 0.0);
}

TEST(MatterportImages, RejectsMissingAndUndecodableFiles) {
    TempDir dir;
    expectDataError([&] { readColorImage(dir.path() / "none.jpg"); }, {"none.jpg", "not found"});
    expectDataError([&] { readDepthImage(dir.path() / "none.png"); }, {"none.png", "not found"});
    expectDataError([&] { readInstanceImage(dir.path() / "none.png"); }, {"none.png"});
    writeBytes(dir.path() / "junk.jpg", "this is not an image at all");
    expectDataError([&] { readColorImage(dir.path() / "junk.jpg"); }, {"junk.jpg", "decode"});
    writeBytes(dir.path() / "junk.png", "\x89PNG\r\n\x1a\nnot really");
    expectDataError([&] { readDepthImage(dir.path() / "junk.png"); }, {"junk.png", "decode"});
    writeBytes(dir.path() / "text.png", "hello");
    expectDataError([&] { readDepthImage(dir.path() / "text.png"); }, {"text.png", "not a PNG"});
    std::filesystem::create_directories(dir.path() / "folder.jpg");
    expectDataError([&] { readColorImage(dir.path() / "folder.jpg"); }, {"folder.jpg"});
}

TEST(MatterportImages, RejectsTruncatedFiles) {
    TempDir dir;
    cv::Mat rgb(64, 64, CV_8UC3, cv::Scalar(10, 120, 230));
    cv::randu(rgb, 0, 255);
    writeColorImage(dir.path() / "full.jpg", rgb);
    const std::string jpg = readBytes(dir.path() / "full.jpg");
    writeBytes(dir.path() / "cut.jpg", jpg.substr(0, jpg.size() / 2));
    expectDataError([&] { readColorImage(dir.path() / "cut.jpg"); }, {"cut.jpg", "truncated"});

    cv::Mat ids(64, 64, CV_16UC1);
    cv::randu(ids, 0, 65535);
    writeInstanceImage(dir.path() / "full.png", ids);
    const std::string png = readBytes(dir.path() / "full.png");
    writeBytes(dir.path() / "cut.png", png.substr(0, png.size() / 2));
    expectDataError([&] { readInstanceImage(dir.path() / "cut.png"); }, {"cut.png", "decode"});
}

TEST(MatterportImages, RejectsWrongChannelsOrBitDepth) {
    TempDir dir;
    const auto eight = dir.path() / "eight.png";
    cv::imwrite(eight.string(), cv::Mat(4, 4, CV_8UC1, cv::Scalar(7)));
    expectDataError([&] { readDepthImage(eight); },
                    {"eight.png", "8-bit", "expected 1 channel, 16-bit"});
    expectDataError([&] { readInstanceImage(eight); }, {"eight.png", "8-bit"});
    const auto rgb16 = dir.path() / "rgb16.png";
    cv::imwrite(rgb16.string(), cv::Mat(4, 4, CV_16UC3, cv::Scalar(1, 2, 3)));
    expectDataError([&] { readDepthImage(rgb16); }, {"rgb16.png", "3 channel"});
    const auto gray = dir.path() / "gray.jpg";
    cv::imwrite(gray.string(), cv::Mat(8, 8, CV_8UC1, cv::Scalar(100)));
    expectDataError([&] { readColorImage(gray); }, {"gray.jpg", "1 channel", "expected 3"});
    const auto rgba = dir.path() / "rgba.png";
    cv::imwrite(rgba.string(), cv::Mat(8, 8, CV_8UC4, cv::Scalar(1, 2, 3, 4)));
    expectDataError([&] { readColorImage(rgba); }, {"rgba.png", "4 channel"});
    // A colour PNG of the right kind is fine.
    const auto ok = dir.path() / "ok.png";
    cv::imwrite(ok.string(), cv::Mat(8, 8, CV_8UC3, cv::Scalar(1, 2, 3)));
    EXPECT_EQ(readColorImage(ok).at<cv::Vec3b>(0, 0), cv::Vec3b(3, 2, 1));
}

TEST(MatterportImages, RejectsUnexpectedSize) {
    TempDir dir;
    const auto path = dir.path() / "d.png";
    writeDepthImage(path, cv::Mat(3, 4, CV_32FC1, cv::Scalar(1.5)));
    EXPECT_EQ(readDepthImage(path).size(), cv::Size(4, 3));
    expectDataError([&] { readDepthImage(path, {3, 4}); }, {"d.png", "image is 4x3, expected 3x4"});
    writeColorImage(dir.path() / "c.jpg", cv::Mat(3, 4, CV_8UC3, cv::Scalar(1, 2, 3)));
    expectDataError([&] { readColorImage(dir.path() / "c.jpg", {640, 480}); }, {"c.jpg", "4x3"});
    writeInstanceImage(dir.path() / "n.png", cv::Mat(3, 4, CV_16UC1, cv::Scalar(9)));
    expectDataError([&] { readInstanceImage(dir.path() / "n.png", {4, 4}); }, {"n.png", "4x3"});
}

TEST(MatterportImages, WritersRejectWrongTypes) {
    TempDir dir;
    expectDataError([&] { writeColorImage(dir.path() / "a.jpg", cv::Mat(2, 2, CV_8UC1)); },
                    {"a.jpg", "CV_8UC3"});
    expectDataError([&] { writeColorImage(dir.path() / "a.jpg", cv::Mat(2, 2, CV_8UC3), 101); },
                    {"a.jpg", "quality"});
    expectDataError([&] { writeDepthImage(dir.path() / "b.png", cv::Mat(2, 2, CV_16UC1)); },
                    {"b.png", "CV_32FC1"});
    expectDataError([&] { writeInstanceImage(dir.path() / "c.png", cv::Mat(2, 2, CV_32FC1)); },
                    {"c.png", "CV_16UC1"});
    expectDataError([&] { writeInstanceImage(dir.path() / "c.png", cv::Mat()); }, {"c.png"});
    EXPECT_EQ(fileCount(dir.path()), 0u);
}
