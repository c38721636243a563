#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <random>

#include "core/errors.h"
#include "core/geometry/view_math.h"
#include "core/viz/colormap.h"
#include "renderer/gl_context.h"
#include "renderer/line_renderer.h"
#include "renderer/point_renderer.h"
#include "renderer/point_splatter.h"
#include "renderer/render_target.h"
#include "renderer/scene_renderer.h"

namespace proreff {
namespace {

// A 64x64 orthographic view of the z = 0 plane, x and y in [-1, 1], looking down.
struct TopView {
    Eigen::Matrix4f view = lookAt({0, 0, 5}, {0, 0, 0}, {0, 1, 0});
    Eigen::Matrix4f proj = orthographic(-1, 1, -1, 1, 0.1f, 10.f);
    // Image pixel (column, row) of a point of the plane.
    static cv::Point pixel(float x, float y) {
        return {static_cast<int>((x + 1.f) * 32.f), static_cast<int>((1.f - y) * 32.f)};
    }
};

cv::Vec3b toPixel(const Eigen::Vector3f& c) {
    return {static_cast<uint8_t>(std::lround(c.x() * 255)),
            static_cast<uint8_t>(std::lround(c.y() * 255)),
            static_cast<uint8_t>(std::lround(c.z() * 255))};
}

bool near(const cv::Vec3b& a, const cv::Vec3b& b, int tol = 2) {
    for (int k = 0; k < 3; ++k) {
        if (std::abs(a[k] - b[k]) > tol) return false;
    }
    return true;
}

class PointRendererTest : public ::testing::TestWithParam<PointPath> {
  protected:
    void SetUp() override {
        ctx_ = createContext("osmesa", 16, 16);
        target_ = std::make_unique<RenderTarget>(64, 64);
        points_ = std::make_unique<PointRenderer>();
        points_->setPositions(positions_);
        points_->setPointSize(5.f);
        points_->setPath(GetParam());
        ASSERT_EQ(points_->activePath(), GetParam());
    }
    cv::Mat render() {
        target_->bind();
        clearBound({1.f, 1.f, 1.f});
        points_->draw(top_.view, top_.proj);
        return target_->readRgb();
    }
    std::unique_ptr<GlContext> ctx_;
    std::unique_ptr<RenderTarget> target_;
    std::unique_ptr<PointRenderer> points_;
    TopView top_;
    std::vector<Eigen::Vector3f> positions_{{-0.5f, -0.5f, 0}, {0.5f, 0.5f, 0}, {0.5f, -0.5f, 0}};
};

TEST_P(PointRendererTest, ScalarsGoThroughTheColormapRange) {
    points_->setScalars({10.f, 20.f, 15.f});
    points_->setRange(10.f, 20.f);
    points_->setColormap("magma");
    const cv::Mat img = render();
    EXPECT_TRUE(
        near(img.at<cv::Vec3b>(TopView::pixel(-0.5f, -0.5f)), toPixel(colormap("magma", 0.f))));
    EXPECT_TRUE(
        near(img.at<cv::Vec3b>(TopView::pixel(0.5f, 0.5f)), toPixel(colormap("magma", 1.f))));
    EXPECT_TRUE(
        near(img.at<cv::Vec3b>(TopView::pixel(0.5f, -0.5f)), toPixel(colormap("magma", 0.5f)), 4));
    EXPECT_EQ(img.at<cv::Vec3b>(TopView::pixel(-0.5f, 0.5f)), cv::Vec3b(255, 255, 255));
    // A new range changes colours without touching any buffer.
    points_->setRange(0.f, 40.f);
    const cv::Mat again = render();
    EXPECT_TRUE(
        near(again.at<cv::Vec3b>(TopView::pixel(0.5f, 0.5f)), toPixel(colormap("magma", 0.5f)), 4));
}

TEST_P(PointRendererTest, ChangingScalarsReuploadsOnlyScalars) {
    points_->setScalars({0.f, 1.f, 0.5f});
    points_->setScalars({1.f, 0.f, 0.5f});
    EXPECT_EQ(points_->uploads().positions, 1);
    EXPECT_EQ(points_->uploads().scalars, 2);
    EXPECT_EQ(points_->uploads().colors, 0);
    const cv::Mat img = render();
    EXPECT_TRUE(
        near(img.at<cv::Vec3b>(TopView::pixel(-0.5f, -0.5f)), toPixel(colormap("viridis", 1.f))));
}

TEST_P(PointRendererTest, NanScalarsUseTheNanColour) {
    points_->setScalars({std::nanf(""), 0.f, 0.f});
    points_->setNanColor({1.f, 0.f, 1.f});
    const cv::Mat img = render();
    EXPECT_EQ(img.at<cv::Vec3b>(TopView::pixel(-0.5f, -0.5f)), cv::Vec3b(255, 0, 255));
}

TEST_P(PointRendererTest, PerPointRgbAndVisibilityMask) {
    points_->setColors({{1, 0, 0}, {0, 1, 0}, {0, 0, 1}});
    points_->setVisibility({1, 0, 1});
    cv::Mat img = render();
    EXPECT_EQ(img.at<cv::Vec3b>(TopView::pixel(-0.5f, -0.5f)), cv::Vec3b(255, 0, 0));
    EXPECT_EQ(img.at<cv::Vec3b>(TopView::pixel(0.5f, 0.5f)), cv::Vec3b(255, 255, 255));
    EXPECT_EQ(img.at<cv::Vec3b>(TopView::pixel(0.5f, -0.5f)), cv::Vec3b(0, 0, 255));
    points_->clearVisibility();
    img = render();
    EXPECT_EQ(img.at<cv::Vec3b>(TopView::pixel(0.5f, 0.5f)), cv::Vec3b(0, 255, 0));
}

TEST_P(PointRendererTest, PointSizeAndShape) {
    points_->setUniformColor({0, 0, 0});
    points_->setPointSize(9.f);
    cv::Mat img = render();
    const cv::Point c = TopView::pixel(-0.5f, -0.5f);
    EXPECT_EQ(img.at<cv::Vec3b>(c + cv::Point(3, 3)), cv::Vec3b(0, 0, 0));  // square corner
    points_->setRound(true);
    img = render();
    EXPECT_EQ(img.at<cv::Vec3b>(c + cv::Point(3, 3)), cv::Vec3b(255, 255, 255));
    EXPECT_EQ(img.at<cv::Vec3b>(c), cv::Vec3b(0, 0, 0));
    points_->setPointSize(1.f);
    img = render();
    EXPECT_EQ(img.at<cv::Vec3b>(c + cv::Point(2, 0)), cv::Vec3b(255, 255, 255));
}

TEST_P(PointRendererTest, RejectsMismatchedArraysAndUnknownMaps) {
    EXPECT_THROW(points_->setScalars({1.f}), UsageError);
    EXPECT_THROW(points_->setColors({{1, 1, 1}}), UsageError);
    EXPECT_THROW(points_->setVisibility({1, 1}), UsageError);
    try {
        points_->setColormap("jet");
        FAIL();
    } catch (const UsageError& e) {
        EXPECT_NE(std::string(e.what()).find("viridis"), std::string::npos);
    }
    EXPECT_EQ(points_->colormapName(), "viridis");
    EXPECT_THROW(points_->setRange(0.f, std::nanf("")), UsageError);
}

TEST_P(PointRendererTest, FitRangeIgnoresNonFiniteValues) {
    points_->setScalars({3.f, std::nanf(""), -2.f});
    points_->fitRangeToScalars();
    EXPECT_FLOAT_EQ(points_->rangeMin(), -2.f);
    EXPECT_FLOAT_EQ(points_->rangeMax(), 3.f);
}

TEST_P(PointRendererTest, NewCountDropsQuantities) {
    points_->setScalars({0.f, 1.f, 0.5f});
    points_->setPositions({{0, 0, 0}});
    EXPECT_EQ(points_->pointCount(), 1u);
    EXPECT_EQ(points_->coloring(), PointColoring::Uniform);
    EXPECT_NO_THROW(render());
}

TEST_P(PointRendererTest, DepthTestsAgainstWhatWasDrawnBefore) {
    // A mesh square at z = 1 covers the left half; points at z = 0 hide behind it, z = 2 not.
    SceneRenderer scene;
    TriangleMesh m;
    m.addBox({-0.5f, 0.f, 1.f}, {0.5f, 1.f, 0.01f}, 0.f, {0, 0, 0}, 1);
    scene.upload(m);
    points_->setPositions({{-0.5f, 0.5f, 0.f}, {-0.5f, -0.5f, 2.f}, {0.5f, 0.5f, 0.f}});
    points_->setUniformColor({1, 0, 0});
    target_->bind();
    clearBound({1.f, 1.f, 1.f});
    scene.setAmbient(1.f);
    scene.draw(top_.view, top_.proj);
    points_->draw(top_.view, top_.proj);
    const cv::Mat img = target_->readRgb();
    EXPECT_EQ(img.at<cv::Vec3b>(TopView::pixel(-0.5f, 0.5f)), cv::Vec3b(0, 0, 0));
    EXPECT_EQ(img.at<cv::Vec3b>(TopView::pixel(-0.5f, -0.5f)), cv::Vec3b(255, 0, 0));
    EXPECT_EQ(img.at<cv::Vec3b>(TopView::pixel(0.5f, 0.5f)), cv::Vec3b(255, 0, 0));
}

INSTANTIATE_TEST_SUITE_P(BothPaths, PointRendererTest,
                         ::testing::Values(PointPath::GlPoints, PointPath::CpuSplat),
                         [](const auto& info) {
                             return info.param == PointPath::GlPoints ? std::string("GlPoints")
                                                                      : std::string("CpuSplat");
                         });

TEST(PointPaths, AutoSplatsOnLlvmpipe) {
    auto ctx = createContext("osmesa", 16, 16);
    PointRenderer points;
    EXPECT_EQ(points.activePath(), PointPath::CpuSplat);  // OSMesa is llvmpipe
}

TEST(PointPaths, SplatAndGlPointsGiveTheSameImage) {
    auto ctx = createContext("osmesa", 16, 16);
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> u(-1.5f, 1.5f);
    std::vector<Eigen::Vector3f> pts(4000);
    std::vector<float> values(pts.size());
    std::vector<uint8_t> mask(pts.size());
    for (size_t i = 0; i < pts.size(); ++i) {
        pts[i] = {u(rng), u(rng), u(rng)};
        values[i] = pts[i].x() + pts[i].z();
        mask[i] = i % 7 != 0;
    }
    PointRenderer points;
    points.setPositions(pts);
    points.setScalars(values);
    points.fitRangeToScalars();
    points.setVisibility(mask);
    RenderTarget target(160, 128);
    const Eigen::Matrix4f view = lookAt({3, -4, 2.5f}, {0, 0, 0});
    const Eigen::Matrix4f proj = perspective(0.9f, 160.f / 128.f, 0.1f, 20.f);
    for (bool round : {false, true}) {
        for (float size : {1.f, 3.f, 4.f}) {
            points.setRound(round);
            points.setPointSize(size);
            cv::Mat images[2];
            for (int k = 0; k < 2; ++k) {
                points.setPath(k == 0 ? PointPath::GlPoints : PointPath::CpuSplat);
                target.bind();
                clearBound({1.f, 1.f, 1.f});
                points.draw(view, proj);
                images[k] = target.readRgb();
            }
            cv::Mat diff;
            cv::absdiff(images[0], images[1], diff);
            cv::Mat grey;
            cv::cvtColor(diff, grey, cv::COLOR_RGB2GRAY);
            const int differing = cv::countNonZero(grey > 6);
            EXPECT_LE(differing, 160 * 128 / 100) << "round " << round << " size " << size;
            EXPECT_GT(cv::countNonZero(images[1].reshape(1) != 255), 1000);
        }
    }
}

TEST(PointPaths, ASplatOnSeveralThreadsIsTheImageOfOnePass) {
    // Every point twice, the copy in another colour: the depth test's ties are everywhere, and
    // one pass keeps the first point of a pixel. Split in two ranges at the copies, the merge
    // must keep the first range's.
    auto ctx = createContext("osmesa", 16, 16);
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> u(-1.5f, 1.5f);
    const size_t half = detail::PointSplatter::kPointsPerThread * 3 / 2;
    std::vector<Eigen::Vector3f> pts(2 * half), colors(2 * half);
    for (size_t i = 0; i < half; ++i) {
        pts[i] = pts[half + i] = {u(rng), u(rng), u(rng)};
        colors[i] = {1.f, 0.2f, 0.f};
        colors[half + i] = {0.f, 0.4f, 1.f};
    }
    detail::SplatInput in;
    in.positions = &pts;
    in.colors = &colors;
    in.mode = 2;
    in.pointSize = 3.f;
    const Eigen::Matrix4f vp =
        perspective(0.9f, 320.f / 240.f, 0.1f, 20.f) * lookAt({3, -4, 2.5f}, {0, 0, 0});
    RenderTarget target(320, 240);
    cv::Mat images[2];
    for (int threads : {1, 2}) {
        detail::PointSplatter splatter;
        splatter.setThreads(threads);
        target.bind();
        clearBound({1.f, 1.f, 1.f});
        splatter.draw(in, vp);
        images[threads - 1] = target.readRgb();
    }
    EXPECT_EQ(cv::countNonZero(images[0].reshape(1) != images[1].reshape(1)), 0);
    // The first copies won every pixel: no blue anywhere.
    int orange = 0, blue = 0;
    for (int y = 0; y < images[1].rows; ++y)
        for (int x = 0; x < images[1].cols; ++x) {
            const cv::Vec3b p = images[1].at<cv::Vec3b>(y, x);
            orange += p == cv::Vec3b(255, 51, 0);
            blue += p == cv::Vec3b(0, 102, 255);
        }
    EXPECT_GT(orange, 10000);
    EXPECT_EQ(blue, 0);
}

TEST(LineRenderer, DrawsColouredSegmentsAndMarkerShapes) {
    auto ctx = createContext("osmesa", 16, 16);
    RenderTarget target(64, 64);
    LineRenderer lines;
    lines.setSegments({{{-0.9f, 0.f, 0.f}, {0.9f, 0.f, 0.f}, {1, 0, 0}},
                       {{0.015625f, -0.9f, 0.f}, {0.015625f, -0.1f, 0.f}, {0, 0, 1}}});
    lines.setMarkers({{{-0.5f, 0.5f, 0.f}, {0, 1, 0}, 11.f, MarkerShape::Square},
                      {{0.5f, 0.5f, 0.f}, {0, 1, 0}, 11.f, MarkerShape::Sphere}});
    EXPECT_EQ(lines.segmentCount(), 2u);
    EXPECT_EQ(lines.markerCount(), 2u);
    target.bind();
    clearBound({1, 1, 1});
    const TopView top;
    lines.draw(top.view, top.proj);
    const cv::Mat img = target.readRgb();
    int red = 0;
    for (int x = 0; x < 64; ++x) {
        for (int y = 30; y <= 33; ++y) red += img.at<cv::Vec3b>(y, x) == cv::Vec3b(255, 0, 0);
    }
    EXPECT_GE(red, 50);  // the horizontal line, one pixel wide, over ~57 columns
    EXPECT_EQ(img.at<cv::Vec3b>(TopView::pixel(0.f, -0.5f)), cv::Vec3b(0, 0, 255));
    const cv::Point square = TopView::pixel(-0.5f, 0.5f), sphere = TopView::pixel(0.5f, 0.5f);
    EXPECT_EQ(img.at<cv::Vec3b>(square + cv::Point(4, 4)), cv::Vec3b(0, 255, 0));
    EXPECT_EQ(img.at<cv::Vec3b>(sphere + cv::Point(5, 5)), cv::Vec3b(255, 255, 255));
    const cv::Vec3b centre = img.at<cv::Vec3b>(sphere);
    EXPECT_GT(centre[1], 100);
    EXPECT_LT(centre[0], 30);
    // Empty sets draw nothing.
    lines.setSegments({});
    lines.setMarkers({});
    target.bind();
    clearBound({1, 1, 1});
    lines.draw(top.view, top.proj);
    EXPECT_EQ(cv::countNonZero(target.readRgb().reshape(1) != 255), 0);
}

}  // namespace
}  // namespace proreff
