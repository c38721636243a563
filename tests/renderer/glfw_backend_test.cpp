// The windowed backend: runs under a display (CI: xvfb-run), skipped without one.
#include <gtest/gtest.h>

#include "core/geometry/view_math.h"
#include "core/viz/colorize.h"
#include "golden.h"
#include "golden_scenes.h"
#include "renderer/gl_api.h"
#include "renderer/gl_context.h"
#include "renderer/render_target.h"
#include "renderer/scene_renderer.h"
#include "test_scenes.h"

namespace proreff {
namespace {

#define REQUIRE_DISPLAY() \
    if (!displayAvailable()) GTEST_SKIP() << "no DISPLAY (run under xvfb-run)"

TEST(GlfwBackend, OpensA33CoreWindow) {
    REQUIRE_DISPLAY();
    auto ctx = createContext("glfw", 160, 128, "proreff test");
    EXPECT_EQ(ctx->name(), "glfw");
    EXPECT_NE(ctx->glfwWindow(), nullptr);
    EXPECT_EQ(gl::loadedBackend(), "glfw");
    EXPECT_EQ(ctx->width(), 160);
    EXPECT_EQ(ctx->height(), 128);
    EXPECT_FALSE(ctx->shouldClose());
    GLint major = 0, minor = 0;
    glGetIntegerv(GL_MAJOR_VERSION, &major);
    glGetIntegerv(GL_MINOR_VERSION, &minor);
    EXPECT_GE(major * 10 + minor, 33);
    ctx->pollEvents();
}

TEST(GlfwBackend, AutoPicksTheWindow) {
    REQUIRE_DISPLAY();
    EXPECT_EQ(createContext("auto", 64, 64)->name(), "glfw");
}

TEST(GlfwBackend, RigImagesMatchOsMesa) {
    REQUIRE_DISPLAY();
    RigImages offscreen, windowed;
    {
        auto ctx = createContext("osmesa", 16, 16);
        SceneRenderer r;
        r.upload(test::boxScene());
        offscreen = r.render(test::testCamera());
    }
    {
        auto ctx = createContext("glfw", 64, 64);
        SceneRenderer r;
        r.upload(test::boxScene());
        windowed = r.render(test::testCamera());
    }
    EXPECT_LE(cv::countNonZero(offscreen.instance != windowed.instance), 10);
    cv::Mat depthDiff;
    cv::absdiff(offscreen.depth, windowed.depth, depthDiff);
    EXPECT_LE(cv::countNonZero(depthDiff > 1e-3), 10);
    EXPECT_GT(cv::countNonZero(windowed.depth), 5000);
}

TEST(GlfwBackend, DrawsTheSceneIntoTheWindowAndSwaps) {
    REQUIRE_DISPLAY();
    auto ctx = createContext("glfw", 160, 128);
    SceneRenderer r;
    r.upload(test::boxScene());
    const CameraView cam = test::testCamera();
    bindDefaultFramebuffer(ctx->width(), ctx->height());
    clearBound({1.f, 1.f, 1.f});
    r.draw(viewMatrix(cam), projectionFromIntrinsics(cam.intrinsics, 0.05f, 100.f));
    const cv::Mat shown = readDefaultFramebufferRgb(ctx->width(), ctx->height());
    ctx->swapBuffers();
    const RigImages rig = r.render(cam);
    // Same camera: the window shows the rig RGB where something was hit, white elsewhere.
    int agree = 0, hit = 0;
    for (int v = 0; v < 128; ++v) {
        for (int u = 0; u < 160; ++u) {
            if (rig.instance.at<uint16_t>(v, u) == 0) {
                agree += shown.at<cv::Vec3b>(v, u) == cv::Vec3b(255, 255, 255);
            } else {
                ++hit;
                agree += shown.at<cv::Vec3b>(v, u) == rig.rgb.at<cv::Vec3b>(v, u);
            }
        }
    }
    EXPECT_GT(hit, 5000);
    EXPECT_GE(agree, 160 * 128 - 40);
}

TEST(GlfwBackend, GoldenImagesMatchInAWindowContext) {
    REQUIRE_DISPLAY();
    auto ctx = createContext("glfw", 64, 64);
    const RigImages rig = test::renderBoxScene();
    test::expectMatchesGolden("box_scene_rgb", rig.rgb, test::kChannel, test::kMean, test::kBad);
    test::expectMatchesGolden("box_scene_instance", colorizeInstances(rig.instance), 0, 0.3,
                              test::kBad);
    test::expectMatchesGolden("point_cloud_viridis", test::renderPointCloud(PointPath::Auto),
                              test::kChannel, test::kMean, test::kBad);
    test::expectMatchesGolden("point_cloud_viridis", test::renderPointCloud(PointPath::GlPoints),
                              test::kChannel, test::kMean, 3 * test::kBad);
    test::expectMatchesGolden("graph_lines", test::renderGraph(), test::kChannel, test::kMean,
                              test::kBad);
}

}  // namespace
}  // namespace proreff
