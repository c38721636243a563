#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <opencv2/imgproc.hpp>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "core/errors.h"
#include "core/geometry/camera.h"
#include "core/matterport/camera_conf.h"
#include "core/matterport/images.h"
#include "core/world/panorama.h"
#include "matterport_test_util.h"

using namespace proreff;
using proreff::testing::expectDataError;
using proreff::testing::TempDir;

namespace {

constexpr double kDeg = M_PI / 180.0;
const Eigen::Vector3d kEye(0.5, -1.0, 1.5);

Eigen::Vector3d heading(double yaw, double pitch) {
    return {std::cos(pitch) * std::cos(yaw), std::cos(pitch) * std::sin(yaw), std::sin(pitch)};
}

/// A square camera at kEye with the given horizontal field of view, principal point centred.
PanoramaImage flatImage(double yaw, double elevation, double hfov, cv::Vec3b colour,
                        int size = 128) {
    const double f = 0.5 * size / std::tan(0.5 * hfov);
    PanoramaImage im;
    im.rgb = cv::Mat(size, size, CV_8UC3, cv::Scalar(colour[0], colour[1], colour[2]));
    im.camera.intrinsics = {size, size, f, f, 0.5 * size, 0.5 * size};
    im.camera.camToWorld = lookPose(kEye, yaw, elevation);
    return im;
}

cv::Vec3b colourAt(const Panorama& p, const Eigen::Vector3d& direction) {
    const Eigen::Vector2d xy = p.pixelOf(direction);
    return p.rgb.at<cv::Vec3b>(int(std::floor(xy.y())), int(std::floor(xy.x())));
}

const std::array<cv::Vec3b, 6> kColours = {cv::Vec3b(200, 30, 30),  cv::Vec3b(30, 200, 30),
                                           cv::Vec3b(30, 30, 200),  cv::Vec3b(200, 200, 30),
                                           cv::Vec3b(200, 30, 200), cv::Vec3b(30, 200, 200)};

std::vector<PanoramaImage> sixCameraRing() {
    std::vector<PanoramaImage> images;
    for (int k = 0; k < 6; ++k)
        images.push_back(flatImage(k * 60 * kDeg, 0, 70 * kDeg, kColours[k]));
    return images;
}

}  // namespace

TEST(PanoramaStitch, SixCameraRingCoversTheHorizon) {
    const Panorama p = stitchPanorama(sixCameraRing());
    ASSERT_EQ(p.rgb.type(), CV_8UC3);
    ASSERT_EQ(p.rgb.cols, 2048);
    ASSERT_EQ(p.rgb.rows, 640);

    for (int k = 0; k < 6; ++k) {
        const double yaw = k * 60 * kDeg;
        EXPECT_EQ(colourAt(p, heading(yaw, 0)), kColours[k]) << "camera " << k;
        EXPECT_EQ(colourAt(p, heading(yaw, 20 * kDeg)), kColours[k]) << "camera " << k;
        // Both neighbours see the overlap; the one whose axis is closer wins.
        EXPECT_EQ(colourAt(p, heading(yaw + 29 * kDeg, 0)), kColours[k]) << "camera " << k;
        EXPECT_EQ(colourAt(p, heading(yaw + 31 * kDeg, 0)), kColours[(k + 1) % 6])
            << "camera " << k;
    }

    const int horizon = int(p.pixelOf({1, 0, 0}).y());
    for (int c = 0; c < p.rgb.cols; ++c) {
        const cv::Vec3b px = p.rgb.at<cv::Vec3b>(horizon, c);
        EXPECT_NE(std::find(kColours.begin(), kColours.end(), px), kColours.end())
            << "column " << c << " is " << px;
    }

    // No camera sees beyond 35 degrees of pitch.
    const int above = int(p.pixelOf(heading(0, 40 * kDeg)).y());
    const int below = int(std::ceil(p.pixelOf(heading(0, -40 * kDeg)).y()));
    ASSERT_GT(above, 10);
    ASSERT_LT(below, p.rgb.rows - 10);
    cv::Mat grey;
    cv::cvtColor(p.rgb, grey, cv::COLOR_RGB2GRAY);
    EXPECT_EQ(cv::countNonZero(grey.rowRange(0, above)), 0);
    EXPECT_EQ(cv::countNonZero(grey.rowRange(below, p.rgb.rows)), 0);
}

// A ring of cameras with a narrow vertical field leaves the top and bottom rows black: the
// covered band holds only rows every pixel of which an image saw, and the cut panorama keeps
// pixels and directions in step.
TEST(PanoramaStitch, TheCoveredBandLeavesOutTheGapsAboveAndBelow) {
    const Panorama full = stitchPanorama(sixCameraRing());  // 70 degrees square: +-35 vertical
    ASSERT_GT(full.coveredTop, 0);
    ASSERT_LT(full.coveredBottom, full.rgb.rows);
    const auto black = [](const cv::Mat& m, int row) {
        int n = 0;
        for (int c = 0; c < m.cols; ++c) n += m.at<cv::Vec3b>(row, c) == cv::Vec3b(0, 0, 0);
        return n;
    };
    EXPECT_GT(black(full.rgb, 0), 0);
    EXPECT_GT(black(full.rgb, full.coveredTop - 1), 0) << "the band could be taller";
    EXPECT_GT(black(full.rgb, full.coveredBottom), 0) << "the band could be taller";
    const Panorama band = coveredBand(full);
    ASSERT_EQ(band.rgb.rows, full.coveredBottom - full.coveredTop);
    EXPECT_EQ(band.layout.height, band.rgb.rows);
    for (int r = 0; r < band.rgb.rows; ++r) ASSERT_EQ(black(band.rgb, r), 0) << r;
    for (const Eigen::Vector3d& d : {heading(0.3, 0.1), heading(-2.0, -0.2), heading(2.5, 0.25)}) {
        const Eigen::Vector2d a = full.pixelOf(d), b = band.pixelOf(d);
        EXPECT_NEAR(a.x(), b.x(), 1e-9);
        EXPECT_NEAR(a.y() - full.coveredTop, b.y(), 1e-6);
        EXPECT_EQ(colourAt(full, d), colourAt(band, d));
    }
    const Panorama again = coveredBand(band);  // already the band: unchanged
    EXPECT_EQ(again.rgb.rows, band.rgb.rows);
}

TEST(PanoramaStitch, FallsBackToAFartherCameraThatSeesTheRay) {
    const cv::Vec3b narrowColour(250, 10, 10), wideColour(10, 10, 250);
    const std::vector<PanoramaImage> images = {
        flatImage(0, 0, 20 * kDeg, narrowColour, 32),      // sees 10 degrees either side
        flatImage(40 * kDeg, 0, 100 * kDeg, wideColour)};  // sees -10 .. 90 degrees
    const Panorama p = stitchPanorama(images, {512, 256});
    EXPECT_EQ(colourAt(p, heading(5 * kDeg, 0)), narrowColour);
    EXPECT_EQ(colourAt(p, heading(-5 * kDeg, 0)), narrowColour);
    EXPECT_EQ(colourAt(p, heading(15 * kDeg, 0)), wideColour);  // closer to the narrow one's axis
    EXPECT_EQ(colourAt(p, heading(80 * kDeg, 0)), wideColour);
    EXPECT_EQ(colourAt(p, heading(-15 * kDeg, 0)), cv::Vec3b(0, 0, 0));
    EXPECT_EQ(colourAt(p, heading(180 * kDeg, 0)), cv::Vec3b(0, 0, 0));
}

TEST(PanoramaStitch, EqualAxesGoToTheEarlierImage) {
    std::vector<PanoramaImage> images = {flatImage(1.0, 0.1, 60 * kDeg, kColours[0]),
                                         flatImage(1.0, 0.1, 60 * kDeg, kColours[1])};
    EXPECT_EQ(colourAt(stitchPanorama(images), heading(1.0, 0.1)), kColours[0]);
    std::swap(images[0], images[1]);
    EXPECT_EQ(colourAt(stitchPanorama(images), heading(1.0, 0.1)), kColours[1]);
}

TEST(PanoramaStitch, TexturedImageKeepsItsOrientation) {
    // Red grows to the right of the image, green downwards; off-centre principal point.
    const int w = 160, h = 120;
    PanoramaImage im;
    im.rgb = cv::Mat(h, w, CV_8UC3);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            im.rgb.at<cv::Vec3b>(y, x) =
                cv::Vec3b(uchar(x * 255 / (w - 1)), uchar(y * 255 / (h - 1)), 100);
    im.camera.intrinsics = {w, h, 120, 115, 75, 66};
    im.camera.camToWorld = lookPose(kEye, 30 * kDeg, 10 * kDeg);
    const Panorama p = stitchPanorama({im}, {1024, 400});

    int inside = 0, outside = 0;
    for (int r = 0; r < p.rgb.rows; ++r) {
        for (int c = 0; c < p.rgb.cols; ++c) {
            const cv::Vec3b got = p.rgb.at<cv::Vec3b>(r, c);
            const auto uvd = project(im.camera, kEye + 3.0 * p.directionOf(c + 0.5, r + 0.5));
            const bool seen =
                uvd && uvd->x() >= 1 && uvd->x() < w - 1 && uvd->y() >= 1 && uvd->y() < h - 1;
            const bool unseen =
                !uvd || uvd->x() < -1 || uvd->x() > w + 1 || uvd->y() < -1 || uvd->y() > h + 1;
            if (seen) {
                ++inside;
                const double red = (uvd->x() - 0.5) * 255 / (w - 1);
                const double green = (uvd->y() - 0.5) * 255 / (h - 1);
                ASSERT_NEAR(got[0], red, 2.5) << "pixel " << c << ", " << r;
                ASSERT_NEAR(got[1], green, 2.5) << "pixel " << c << ", " << r;
                ASSERT_EQ(got[2], 100);
            } else if (unseen) {
                ++outside;
                ASSERT_EQ(got, cv::Vec3b(0, 0, 0)) << "pixel " << c << ", " << r;
            }
        }
    }
    EXPECT_GT(inside, 5000);
    EXPECT_GT(outside, 100000);

    // To the right of the axis (smaller azimuth) is further right in both.
    const Eigen::Vector2d axis = p.pixelOf(heading(30 * kDeg, 10 * kDeg));
    const Eigen::Vector2d rightUp = p.pixelOf(heading(20 * kDeg, 20 * kDeg));
    EXPECT_GT(rightUp.x(), axis.x());
    EXPECT_LT(rightUp.y(), axis.y());
    const cv::Vec3b a = colourAt(p, heading(30 * kDeg, 10 * kDeg));
    const cv::Vec3b b = colourAt(p, heading(20 * kDeg, 20 * kDeg));
    EXPECT_GT(b[0], a[0] + 20);
    EXPECT_LT(b[1] + 20, a[1]);
}

TEST(PanoramaStitch, SameResultOnAnyThreadCount) {
    std::vector<PanoramaImage> images = sixCameraRing();
    for (int k = 0; k < 6; ++k) {
        cv::randu(images[k].rgb, cv::Scalar::all(0), cv::Scalar::all(256));
        images.push_back(flatImage(k * 60 * kDeg + 0.5, 30 * kDeg, 70 * kDeg, kColours[k]));
    }
    const PanoramaLayout layout{700, 333, 80 * kDeg, -60 * kDeg};
    const Panorama one = stitchPanorama(images, layout, 1);
    const Panorama three = stitchPanorama(images, layout, 3);
    EXPECT_EQ(cv::norm(one.rgb, three.rgb, cv::NORM_INF), 0.0);
}

TEST(PanoramaStitch, RejectsBadInput) {
    EXPECT_THROW(stitchPanorama({}), UsageError);
    const std::vector<PanoramaImage> ok = sixCameraRing();
    EXPECT_THROW(stitchPanorama(ok, {0, 640}), UsageError);
    EXPECT_THROW(stitchPanorama(ok, {2048, 0}), UsageError);
    EXPECT_THROW(stitchPanorama(ok, {64, 64, 0.2, 0.2}), UsageError);
    EXPECT_THROW(stitchPanorama(ok, {64, 64, -0.2, 0.2}), UsageError);
    EXPECT_THROW(stitchPanorama(ok, {64, 64, 2.0, 0.0}), UsageError);

    std::vector<PanoramaImage> bad = ok;
    bad[2].camera.intrinsics.width = 100;
    EXPECT_THROW(stitchPanorama(bad, {64, 64}), UsageError);
    bad = ok;
    bad[3].rgb = cv::Mat(128, 128, CV_8UC1, cv::Scalar(7));
    EXPECT_THROW(stitchPanorama(bad, {64, 64}), UsageError);
    bad = ok;
    bad[1].camera.intrinsics.fx = 0;
    EXPECT_THROW(stitchPanorama(bad, {64, 64}), UsageError);
    bad = ok;
    bad[0].camera.camToWorld.topLeftCorner<3, 3>().setZero();
    EXPECT_THROW(stitchPanorama(bad, {64, 64}), UsageError);
}

TEST(PanoramaLayoutMath, AzimuthRunsRightToLeftFromPlusPi) {
    Panorama p;
    const double w = p.layout.width, h = p.layout.height;
    EXPECT_NEAR(p.pixelOf({-1, 0, 0}).x(), 0, 1e-9);       // azimuth +pi
    EXPECT_EQ(p.pixelOf({-1, -0.0, 0}).x(), 0);            // azimuth -pi wraps to 0
    EXPECT_NEAR(p.pixelOf({-1, -1e-12, 0}).x(), w, 1e-6);  // just right of -pi
    EXPECT_LT(p.pixelOf({-1, -1e-12, 0}).x(), w);
    EXPECT_NEAR(p.pixelOf({1, 0, 0}).x(), w / 2, 1e-9);       // azimuth 0
    EXPECT_NEAR(p.pixelOf({0, 1, 0}).x(), w / 4, 1e-9);       // +y, to the left of +x
    EXPECT_NEAR(p.pixelOf({0, -3, 0}).x(), 3 * w / 4, 1e-9);  // turning right
    EXPECT_NEAR(p.pixelOf({1, 0, 0}).y(), h / 2, 1e-9);       // symmetric pitch window
    EXPECT_NEAR(p.pixelOf(heading(0.3, p.layout.pitchMax)).y(), 0, 1e-9);
    EXPECT_NEAR(p.pixelOf(heading(0.3, p.layout.pitchMin)).y(), h, 1e-9);
    EXPECT_LT(p.pixelOf({1, 0, 10}).y(), 0);
    EXPECT_GT(p.pixelOf({1, 0, -10}).y(), h);

    EXPECT_NEAR(azimuthOf({0, 2, 5}), M_PI / 2, 1e-12);
    EXPECT_NEAR(pitchOf({0, 2, 2}), M_PI / 4, 1e-12);
    EXPECT_EQ(azimuthOf(Eigen::Vector3d::Zero()), 0);
    EXPECT_EQ(pitchOf(Eigen::Vector3d::Zero()), 0);
}

TEST(PanoramaLayoutMath, PixelAndDirectionRoundTrip) {
    std::mt19937 rng(7);
    for (const PanoramaLayout& layout :
         {PanoramaLayout{}, PanoramaLayout{777, 301, 80 * kDeg, -20 * kDeg}}) {
        Panorama p;
        p.layout = layout;
        std::uniform_real_distribution<double> azimuth(-M_PI, M_PI), length(0.2, 5.0);
        std::uniform_real_distribution<double> pitch(layout.pitchMin, layout.pitchMax);
        for (int i = 0; i < 1000; ++i) {
            const Eigen::Vector3d d = heading(azimuth(rng), pitch(rng));
            const Eigen::Vector2d xy = p.pixelOf(length(rng) * d);
            ASSERT_GE(xy.x(), 0);
            ASSERT_LT(xy.x(), layout.width);
            ASSERT_GE(xy.y(), 0);
            ASSERT_LE(xy.y(), layout.height);
            const Eigen::Vector3d back = p.directionOf(xy.x(), xy.y());
            ASSERT_NEAR(back.norm(), 1, 1e-12);
            ASSERT_LT((back - d).norm(), 1e-9) << d.transpose();
        }
        std::uniform_real_distribution<double> x(0, layout.width), y(0, layout.height);
        for (int i = 0; i < 1000; ++i) {
            const double px = x(rng), py = y(rng);
            const Eigen::Vector2d xy = p.pixelOf(p.directionOf(px, py));
            ASSERT_NEAR(xy.x(), px, 1e-7);
            ASSERT_NEAR(xy.y(), py, 1e-7);
            ASSERT_LT((p.directionOf(px + layout.width, py) - p.directionOf(px, py)).norm(), 1e-9);
        }
    }
}

namespace {

/// A scan "s" with viewpoint "p0" (three images, 80 x 60) and "p1" (one), colours per image.
struct TinyScan {
    TempDir dir;
    CameraConf conf;
    std::vector<cv::Vec3b> colours = {cv::Vec3b(220, 40, 40), cv::Vec3b(40, 220, 40),
                                      cv::Vec3b(40, 40, 220), cv::Vec3b(200, 200, 200)};

    TinyScan() {
        const std::array<std::pair<std::string, int>, 4> ids = {
            std::pair<std::string, int>{"p0", 0}, {"p0", 2}, {"p0", 4}, {"p1", 0}};
        for (size_t i = 0; i < ids.size(); ++i) {
            ConfImage im;
            im.pano = ids[i].first;
            im.camera = int(i % 3);
            im.yaw = ids[i].second;
            im.intrinsics = {0, 0, 70.5 + i, 71.25, 40.5, 29.75};
            im.camToWorld = lookPose({1.0 + i, 2.0, 1.5}, 0.3 + i, -0.2 * double(i % 3));
            conf.images.push_back(im);
            const cv::Mat rgb(60, 80, CV_8UC3,
                              cv::Scalar(colours[i][0], colours[i][1], colours[i][2]));
            writeColorImage(colorImagePath(dir.path(), "s", im.pano, im.camera, im.yaw), rgb, 95);
        }
        writeCameraConf(cameraConfPath(dir.path(), "s"), conf);
    }
};

}  // namespace

TEST(PanoramaRead, ReadsEveryImageOfTheViewpointWithItsCamera) {
    const TinyScan scan;
    const std::vector<PanoramaImage> images = readPanoramaImages(scan.dir.path(), "s", "p0");
    ASSERT_EQ(images.size(), 3u);
    for (size_t i = 0; i < images.size(); ++i) {
        const PanoramaImage& im = images[i];
        const ConfImage& want = scan.conf.images[i];
        ASSERT_EQ(im.rgb.type(), CV_8UC3);
        EXPECT_EQ(im.rgb.cols, 80);
        EXPECT_EQ(im.rgb.rows, 60);
        EXPECT_EQ(im.camera.intrinsics.width, 80);
        EXPECT_EQ(im.camera.intrinsics.height, 60);
        EXPECT_DOUBLE_EQ(im.camera.intrinsics.fx, want.intrinsics.fx);
        EXPECT_DOUBLE_EQ(im.camera.intrinsics.fy, want.intrinsics.fy);
        EXPECT_DOUBLE_EQ(im.camera.intrinsics.cx, want.intrinsics.cx);
        EXPECT_DOUBLE_EQ(im.camera.intrinsics.cy, want.intrinsics.cy);
        EXPECT_LT((im.camera.camToWorld - want.camToWorld).norm(), 1e-12) << "image " << i;
        const cv::Scalar mean = cv::mean(im.rgb);
        for (int ch = 0; ch < 3; ++ch)
            EXPECT_NEAR(mean[ch], scan.colours[i][ch], 4) << "image " << i << " channel " << ch;
    }
    EXPECT_EQ(readPanoramaImages(scan.dir.path(), "s", "p1", 1).size(), 1u);
}

TEST(PanoramaRead, MissingImageNamesTheFile) {
    const TinyScan scan;
    const auto missing = colorImagePath(scan.dir.path(), "s", "p0", 1, 2);
    std::filesystem::remove(missing);
    expectDataError([&] { readPanoramaImages(scan.dir.path(), "s", "p0"); }, {missing.string()});
    EXPECT_EQ(readPanoramaImages(scan.dir.path(), "s", "p1").size(), 1u);
}

TEST(PanoramaRead, UnknownViewpointOrMissingConfNamesTheConf) {
    const TinyScan scan;
    const std::string conf = cameraConfPath(scan.dir.path(), "s").string();
    expectDataError([&] { readPanoramaImages(scan.dir.path(), "s", "p9"); }, {conf, "p9"});
    expectDataError([&] { readPanoramaImages(scan.dir.path(), "t", "p0"); },
                    {cameraConfPath(scan.dir.path(), "t").string()});
}
