#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/errors.h"
#include "core/features/unproject.h"
#include "core/geometry/camera.h"

namespace proreff {
namespace {

CameraView testCamera(int w, int h) {
    CameraView cam;
    cam.intrinsics = {w, h, 0.9 * w, 0.9 * w, 0.5 * w, 0.5 * h};
    cam.camToWorld = lookPose({1.0, -2.0, 1.5}, 0.7, -0.3);
    return cam;
}

TEST(UnprojectPatches, ConstantDepthLandsOnThePlaneAtThatDepth) {
    const CameraView cam = testCamera(80, 60);
    const cv::Mat depth(60, 80, CV_32FC1, cv::Scalar(2.5f));
    const auto points = unprojectPatches(depth, cam, 6, 8);
    ASSERT_EQ(points.size(), 48u);
    const Eigen::Vector3d forward = -cam.camToWorld.block<3, 1>(0, 2);
    const Eigen::Vector3d origin = cam.camToWorld.block<3, 1>(0, 3);
    for (size_t i = 0; i < points.size(); ++i) {
        const PatchPoint& p = points[i];
        EXPECT_EQ(p.row, int(i) / 8);
        EXPECT_EQ(p.col, int(i) % 8);
        const Eigen::Vector3d world = p.position.cast<double>();
        EXPECT_NEAR((world - origin).dot(forward), 2.5, 1e-5);
        // Projects back onto the centre of its cell in the full-size image.
        const auto uvd = project(cam, world);
        ASSERT_TRUE(uvd);
        EXPECT_NEAR(uvd->x(), (p.col + 0.5) * 10.0, 1e-3);
        EXPECT_NEAR(uvd->y(), (p.row + 0.5) * 10.0, 1e-3);
    }
}

TEST(UnprojectPatches, DropsCellsWithTooFewReadingsAndTakesTheMedian) {
    const CameraView cam = testCamera(40, 40);
    cv::Mat depth(40, 40, CV_32FC1, cv::Scalar(3.0f));
    // 4 x 4 grid of 10 x 10 cells.
    depth(cv::Rect(0, 0, 10, 6)).setTo(0.f);  // cell (0,0): 40% valid -> dropped
    depth(cv::Rect(10, 0, 10, 4)).setTo(std::numeric_limits<float>::quiet_NaN());  // 60% valid
    depth(cv::Rect(20, 0, 10, 1)).setTo(100.f);  // cell (0,2): outliers do not move the median
    depth(cv::Rect(30, 0, 10, 10)).setTo(-1.f);  // cell (0,3): nothing valid
    const auto points = unprojectPatches(depth, cam, 4, 4);
    ASSERT_EQ(points.size(), 14u);
    EXPECT_EQ(points[0].row, 0);
    EXPECT_EQ(points[0].col, 1);
    EXPECT_EQ(points[1].col, 2);
    const Eigen::Vector3d forward = -cam.camToWorld.block<3, 1>(0, 2);
    const Eigen::Vector3d origin = cam.camToWorld.block<3, 1>(0, 3);
    for (const auto& p : points)
        EXPECT_NEAR((p.position.cast<double>() - origin).dot(forward), 3.0, 1e-5);
}

TEST(UnprojectPatches, MedianOfEvenCountAveragesTheMiddlePair) {
    CameraView cam = testCamera(2, 1);
    cv::Mat depth = (cv::Mat_<float>(1, 2) << 2.f, 4.f);
    const auto points = unprojectPatches(depth, cam, 1, 1);
    ASSERT_EQ(points.size(), 1u);
    const Eigen::Vector3d forward = -cam.camToWorld.block<3, 1>(0, 2);
    EXPECT_NEAR((points[0].position.cast<double>() - cam.camToWorld.block<3, 1>(0, 3)).dot(forward),
                3.0, 1e-5);
}

TEST(UnprojectPatches, BadInputsThrowDataError) {
    const CameraView cam = testCamera(80, 60);
    EXPECT_THROW(unprojectPatches(cv::Mat(60, 80, CV_16UC1, cv::Scalar(1)), cam, 6, 8), DataError);
    EXPECT_THROW(unprojectPatches(cv::Mat(30, 40, CV_32FC1, cv::Scalar(1)), cam, 6, 8), DataError);
    EXPECT_THROW(unprojectPatches(cv::Mat(60, 80, CV_32FC1, cv::Scalar(1)), cam, 0, 8), DataError);
    EXPECT_THROW(unprojectPatches(cv::Mat(60, 80, CV_32FC1, cv::Scalar(1)), cam, 61, 8), DataError);
    try {
        unprojectPatches(cv::Mat(30, 40, CV_32FC1, cv::Scalar(1)), cam, 6, 8, "scan/d0_1.png");
        FAIL() << "no throw";
    } catch (const DataError& e) {
        EXPECT_EQ(e.path(), "scan/d0_1.png");
        EXPECT_NE(e.problem().find("intrinsics"), std::string::npos);
    }
}

}  // namespace
}  // namespace proreff
