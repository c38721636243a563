#include "core/geometry/view_math.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

namespace proreff {
namespace {

Eigen::Vector3f toNdc(const Eigen::Matrix4f& m, const Eigen::Vector3f& p) {
    const Eigen::Vector4f c = m * p.homogeneous();
    return c.head<3>() / c.w();
}

TEST(ViewMath, LookAtPutsTheEyeAtTheOriginLookingDownMinusZ) {
    const Eigen::Vector3f eye(1, 2, 3), target(4, -1, 2);
    const Eigen::Matrix4f v = lookAt(eye, target);
    EXPECT_LT((v * eye.homogeneous()).head<3>().norm(), 1e-5f);
    const Eigen::Vector3f t = (v * target.homogeneous()).head<3>();
    EXPECT_NEAR(t.x(), 0, 1e-5);
    EXPECT_NEAR(t.y(), 0, 1e-5);
    EXPECT_NEAR(t.z(), -(target - eye).norm(), 1e-5);
    // World up stays up in the image.
    EXPECT_GT((v * Eigen::Vector4f(1, 2, 4, 1)).y(), 0.f);
}

TEST(ViewMath, PerspectiveMapsNearAndFarToTheClipRange) {
    const Eigen::Matrix4f p = perspective(1.0f, 1.5f, 0.5f, 20.f);
    EXPECT_NEAR(toNdc(p, {0, 0, -0.5f}).z(), -1.f, 1e-5);
    EXPECT_NEAR(toNdc(p, {0, 0, -20.f}).z(), 1.f, 1e-4);
    const float h = std::tan(0.5f) * 2.f;  // top edge of the view at depth 2
    EXPECT_NEAR(toNdc(p, {0, h, -2.f}).y(), 1.f, 1e-5);
    EXPECT_NEAR(toNdc(p, {1.5f * h, 0, -2.f}).x(), 1.f, 1e-5);
}

TEST(ViewMath, OrthographicMapsTheBoxCorners) {
    const Eigen::Matrix4f o = orthographic(-2, 4, -1, 3, 1, 11);
    EXPECT_TRUE(toNdc(o, {-2, -1, -1}).isApprox(Eigen::Vector3f(-1, -1, -1), 1e-5f));
    EXPECT_TRUE(toNdc(o, {4, 3, -11}).isApprox(Eigen::Vector3f(1, 1, 1), 1e-5f));
}

// Window coordinates of a world point through the GL pipeline.
Eigen::Vector2d window(const CameraView& cam, const Eigen::Matrix4f& proj,
                       const Eigen::Vector3d& world) {
    const Eigen::Vector4d clip =
        proj.cast<double>() * cam.camToWorld.inverse() * world.homogeneous();
    const Eigen::Vector2d ndc = clip.head<2>() / clip.w();
    return {(ndc.x() + 1) / 2 * cam.intrinsics.width, (ndc.y() + 1) / 2 * cam.intrinsics.height};
}

TEST(ViewMath, ProjectionFromIntrinsicsAgreesWithProject) {
    CameraView cam;
    cam.intrinsics = {640, 480, 520.5, 515.2, 318.7, 244.1};
    cam.camToWorld = lookPose({1.0, -2.0, 1.5}, 0.4, -0.2);
    const Eigen::Matrix4f bottomUp = projectionFromIntrinsics(cam.intrinsics, 0.05f, 50.f);
    const Eigen::Matrix4f topDown = projectionFromIntrinsics(cam.intrinsics, 0.05f, 50.f, true);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(0, 640), v(0, 480), d(0.3, 30);
    for (int i = 0; i < 200; ++i) {
        const double pu = u(rng), pv = v(rng), depth = d(rng);
        const Eigen::Vector3d world = unproject(cam, pu, pv, depth);
        const auto expected = project(cam, world);
        ASSERT_TRUE(expected);
        const Eigen::Vector2d a = window(cam, bottomUp, world);
        EXPECT_NEAR(a.x(), expected->x(), 2e-3);
        EXPECT_NEAR(a.y(), 480 - expected->y(), 2e-3);
        const Eigen::Vector2d b = window(cam, topDown, world);
        EXPECT_NEAR(b.x(), expected->x(), 2e-3);
        EXPECT_NEAR(b.y(), expected->y(), 2e-3);
    }
}

TEST(ViewMath, ViewMatrixInvertsCamToWorld) {
    CameraView cam;
    cam.camToWorld = lookPose({3, 1, 1.2}, -1.0, 0.1);
    const Eigen::Matrix4f v = viewMatrix(cam);
    EXPECT_TRUE((v.cast<double>() * cam.camToWorld).isIdentity(1e-5));
}

TEST(OrbitCamera, EyeSitsAtDistanceAboveTarget) {
    OrbitCamera c;
    c.target = {1, 2, 3};
    c.distance = 5;
    c.pitch = 0.5f;
    EXPECT_NEAR((c.eye() - c.target).norm(), 5.f, 1e-5);
    EXPECT_NEAR(c.eye().z() - 3.f, 5.f * std::sin(0.5f), 1e-5);
    // The target is in the middle of the view.
    const Eigen::Vector3f ndc = toNdc(c.projection(1.3f) * c.view(), c.target);
    EXPECT_NEAR(ndc.x(), 0, 1e-5);
    EXPECT_NEAR(ndc.y(), 0, 1e-5);
}

TEST(OrbitCamera, OrbitClampsPitchAndZoomKeepsDistancePositive) {
    OrbitCamera c;
    c.orbit(0.f, 10.f);
    EXPECT_FLOAT_EQ(c.pitch, 1.55f);
    EXPECT_TRUE(c.view().allFinite());  // straight down still has a valid view
    c.zoom(1e-6f);
    EXPECT_GE(c.distance, 0.01f);
    const float d = c.distance;
    c.zoom(-1.f);
    EXPECT_EQ(c.distance, d);
}

TEST(OrbitCamera, PanMovesTheTargetAcrossTheView) {
    OrbitCamera c;
    c.pitch = 0.f;
    c.yaw = 0.f;  // eye on +x looking towards -x: screen right is -y... check via the view matrix
    const Eigen::Vector3f before = c.target;
    c.pan(0.5f, 0.f);
    const Eigen::Vector3f moved = c.target - before;
    EXPECT_NEAR(moved.z(), 0, 1e-5);
    const Eigen::Matrix4f v = c.view();
    const Eigen::Vector3f right = v.block<1, 3>(0, 0).transpose();
    EXPECT_GT(right.dot(moved), 0.f);  // moved to the right in the view
}

TEST(OrbitCamera, FrameFitsTheBoxInBothProjections) {
    OrbitCamera c;
    const Eigen::Vector3f lo(-10, -4, 0), hi(12, 6, 7);
    c.frame(lo, hi);
    for (bool ortho : {false, true}) {
        c.orthographic = ortho;
        const Eigen::Matrix4f m = c.projection(1.0f) * c.view();
        for (int k = 0; k < 8; ++k) {
            const Eigen::Vector3f p(k & 1 ? hi.x() : lo.x(), k & 2 ? hi.y() : lo.y(),
                                    k & 4 ? hi.z() : lo.z());
            const Eigen::Vector3f ndc = toNdc(m, p);
            EXPECT_LE(ndc.cwiseAbs().maxCoeff(), 1.f) << "corner " << k << " ortho " << ortho;
        }
    }
}

// A half-width view (a field beside another) fits the box only when framing knows its aspect.
TEST(OrbitCamera, FrameFitsANarrowView) {
    const Eigen::Vector3f lo(-10, -4, 0), hi(12, 6, 7);
    const auto worst = [&](const OrbitCamera& c, float aspect) {
        const Eigen::Matrix4f m = c.projection(aspect) * c.view();
        float out = 0;
        for (int k = 0; k < 8; ++k)
            out = std::max(out, toNdc(m, {k & 1 ? hi.x() : lo.x(), k & 2 ? hi.y() : lo.y(),
                                          k & 4 ? hi.z() : lo.z()})
                                    .cwiseAbs()
                                    .maxCoeff());
        return out;
    };
    OrbitCamera square, narrow;
    square.frame(lo, hi);
    narrow.frame(lo, hi, 0.45f);
    EXPECT_GT(worst(square, 0.45f), 1.f) << "framed for a square view, the narrow one cuts it";
    EXPECT_LE(worst(narrow, 0.45f), 1.f);
    OrbitCamera wide;
    wide.frame(lo, hi, 2.f);
    EXPECT_FLOAT_EQ(wide.distance, square.distance) << "a wide view: the height decides";
}

}  // namespace
}  // namespace proreff
