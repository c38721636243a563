#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "core/geometry/camera.h"
#include "core/geometry/mesh.h"

using namespace proreff;

TEST(Camera, UnprojectInvertsProject) {
    CameraView cam;
    cam.intrinsics = {320, 256, 270, 270, 160, 128};
    cam.camToWorld = lookPose({1, 2, 1.5}, 0.7, -0.3);
    const Eigen::Vector3d world(3.2, 3.9, 0.8);
    auto uvd = project(cam, world);
    ASSERT_TRUE(uvd);
    const Eigen::Vector3d back = unproject(cam, uvd->x(), uvd->y(), uvd->z());
    EXPECT_LT((back - world).norm(), 1e-9);
}

TEST(Camera, LookPoseLooksAlongHeading) {
    CameraView cam;
    cam.intrinsics = {100, 100, 50, 50, 50, 50};
    cam.camToWorld = lookPose({0, 0, 1.5}, M_PI / 2, 0);
    auto uvd = project(cam, {0, 5, 1.5});  // straight ahead along +y
    ASSERT_TRUE(uvd);
    EXPECT_NEAR(uvd->x(), 50, 1e-9);
    EXPECT_NEAR(uvd->y(), 50, 1e-9);
    EXPECT_NEAR(uvd->z(), 5, 1e-9);
    EXPECT_FALSE(project(cam, {0, -5, 1.5}));  // behind
    auto above = project(cam, {0, 5, 2.5});
    ASSERT_TRUE(above);
    EXPECT_LT(above->y(), 50);  // higher in the world is higher in the image (smaller v)
}

TEST(Mesh, BoxHasTwelveOutwardTriangles) {
    TriangleMesh m;
    m.addBox({1, 1, 1}, {0.5f, 1.f, 2.f}, 0.3f, {1, 0, 0}, 7);
    EXPECT_EQ(m.triangleCount(), 12u);
    EXPECT_EQ(m.vertexCount(), 24u);
    for (size_t t = 0; t < m.triangleCount(); ++t) {
        const auto& a = m.positions[m.indices[3 * t]];
        const auto& b = m.positions[m.indices[3 * t + 1]];
        const auto& c = m.positions[m.indices[3 * t + 2]];
        const Eigen::Vector3f n = (b - a).cross(c - a);
        const Eigen::Vector3f out = (a + b + c) / 3.f - Eigen::Vector3f(1, 1, 1);
        EXPECT_GT(n.dot(out), 0.f) << "triangle " << t << " winds inwards";
        EXPECT_EQ(m.instances[m.indices[3 * t]], 7u);
    }
}
