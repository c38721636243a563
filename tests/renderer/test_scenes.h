#pragma once
// Shared fixtures of the renderer tests: a small fixed box scene and cameras looking at it.
#include <Eigen/Core>
#include <vector>

#include "core/geometry/camera.h"
#include "core/geometry/mesh.h"

namespace proreff::test {

struct TestBox {
    Eigen::Vector3f center, half;
    float yaw;
    Eigen::Vector3f color;
    uint32_t instance;
};

/// A floor, two walls, three boxes (one rotated) and a cylinder.
inline std::vector<TestBox> testBoxes() {
    return {
        {{0, 0, -0.05f}, {3, 3, 0.05f}, 0, {0.7f, 0.7f, 0.65f}, 1},
        {{0, 3, 1.2f}, {3, 0.05f, 1.2f}, 0, {0.8f, 0.75f, 0.6f}, 2},
        {{-3, 0, 1.2f}, {0.05f, 3, 1.2f}, 0, {0.6f, 0.7f, 0.8f}, 3},
        {{0.5f, 1, 0.4f}, {0.4f, 0.3f, 0.4f}, 0.5f, {0.8f, 0.2f, 0.2f}, 4},
        {{-1.2f, 0.3f, 0.25f}, {0.25f, 0.5f, 0.25f}, 0, {0.2f, 0.6f, 0.25f}, 5},
        {{1.9f, 0.2f, 0.6f}, {0.2f, 0.2f, 0.6f}, -0.3f, {0.2f, 0.3f, 0.85f}, 6},
    };
}

inline TriangleMesh boxScene() {
    TriangleMesh m;
    for (const auto& b : testBoxes()) m.addBox(b.center, b.half, b.yaw, b.color, b.instance);
    m.addCylinder({-0.5f, -1.2f, 0}, 0.3f, 0.9f, {0.9f, 0.8f, 0.1f}, 7, 24);
    return m;
}

/// A 160x128 camera 1.5 m high at (2.5, -2.5), looking at the scene (slightly down).
inline CameraView testCamera(int w = 160, int h = 128) {
    CameraView cam;
    cam.intrinsics = Intrinsics{w, h, 0.6 * w, 0.6 * w, 0.5 * w + 0.7, 0.5 * h - 1.3};
    cam.camToWorld = lookPose({3.6, -3.4, 1.9}, 2.3, -0.22);
    return cam;
}

}  // namespace proreff::test
