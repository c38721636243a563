#include "core/geometry/view_math.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace proreff {

Eigen::Matrix4f lookAt(const Eigen::Vector3f& eye, const Eigen::Vector3f& target,
                       const Eigen::Vector3f& up) {
    const Eigen::Vector3f f = (target - eye).normalized();
    const Eigen::Vector3f s = f.cross(up).normalized();
    const Eigen::Vector3f u = s.cross(f);
    Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
    m.block<1, 3>(0, 0) = s.transpose();
    m.block<1, 3>(1, 0) = u.transpose();
    m.block<1, 3>(2, 0) = -f.transpose();
    m(0, 3) = -s.dot(eye);
    m(1, 3) = -u.dot(eye);
    m(2, 3) = f.dot(eye);
    return m;
}

Eigen::Matrix4f perspective(float fovY, float aspect, float n, float f) {
    const float t = 1.f / std::tan(fovY / 2.f);
    Eigen::Matrix4f m = Eigen::Matrix4f::Zero();
    m(0, 0) = t / aspect;
    m(1, 1) = t;
    m(2, 2) = -(f + n) / (f - n);
    m(2, 3) = -2.f * f * n / (f - n);
    m(3, 2) = -1.f;
    return m;
}

Eigen::Matrix4f orthographic(float l, float r, float b, float t, float n, float f) {
    Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
    m(0, 0) = 2.f / (r - l);
    m(1, 1) = 2.f / (t - b);
    m(2, 2) = -2.f / (f - n);
    m(0, 3) = -(r + l) / (r - l);
    m(1, 3) = -(t + b) / (t - b);
    m(2, 3) = -(f + n) / (f - n);
    return m;
}

Eigen::Matrix4f projectionFromIntrinsics(const Intrinsics& k, float n, float f, bool rowsTopDown) {
    // x_win = u  <=>  x_clip = (2 fx / W) x + (1 - 2 cx / W) z   (w_clip = -z = depth)
    // bottom-up rows: y_win = H - v; top-down rows: y_win = v.
    const double w = k.width, h = k.height;
    Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
    m(0, 0) = 2.0 * k.fx / w;
    m(0, 2) = 1.0 - 2.0 * k.cx / w;
    m(1, 1) = 2.0 * k.fy / h;
    m(1, 2) = 2.0 * k.cy / h - 1.0;
    if (rowsTopDown) m.row(1) = -m.row(1);
    m(2, 2) = -(f + n) / static_cast<double>(f - n);
    m(2, 3) = -2.0 * f * n / static_cast<double>(f - n);
    m(3, 2) = -1.0;
    return m.cast<float>();
}

Eigen::Matrix4f viewMatrix(const CameraView& cam) {
    return cam.camToWorld.inverse().cast<float>();
}

Eigen::Vector3f OrbitCamera::eye() const {
    const Eigen::Vector3f dir(std::cos(pitch) * std::cos(yaw), std::cos(pitch) * std::sin(yaw),
                              std::sin(pitch));
    return target + distance * dir;
}

Eigen::Matrix4f OrbitCamera::view() const {
    // Near the poles the world up is almost parallel to the view: use the heading as up instead.
    Eigen::Vector3f up = Eigen::Vector3f::UnitZ();
    if (std::abs(pitch) > 1.5f) {
        up = Eigen::Vector3f(-std::cos(yaw), -std::sin(yaw), 0.f) * (pitch > 0 ? 1.f : -1.f);
    }
    return lookAt(eye(), target, up);
}

Eigen::Matrix4f OrbitCamera::projection(float aspect) const {
    if (!orthographic) return perspective(fovY, aspect, nearZ, farZ);
    const float halfH = distance * std::tan(fovY / 2.f);
    return proreff::orthographic(-halfH * aspect, halfH * aspect, -halfH, halfH, nearZ, farZ);
}

void OrbitCamera::orbit(float dYaw, float dPitch) {
    yaw = std::remainder(yaw + dYaw, 2.f * static_cast<float>(M_PI));
    pitch = std::clamp(pitch + dPitch, -1.55f, 1.55f);
}

void OrbitCamera::zoom(float factor) {
    if (factor > 0) distance = std::max(0.01f, distance * factor);
}

void OrbitCamera::pan(float dx, float dy) {
    const Eigen::Matrix4f v = view();
    const Eigen::Vector3f right = v.block<1, 3>(0, 0).transpose();
    const Eigen::Vector3f up = v.block<1, 3>(1, 0).transpose();
    const float visible = 2.f * distance * std::tan(fovY / 2.f);
    target += visible * (dx * right + dy * up);
}

void OrbitCamera::frame(const Eigen::Vector3f& boxMin, const Eigen::Vector3f& boxMax,
                        float aspect) {
    target = 0.5f * (boxMin + boxMax);
    const float radius = std::max(0.5f * (boxMax - boxMin).norm(), 0.01f);
    const float halfX = std::atan(std::max(aspect, 1e-3f) * std::tan(fovY / 2.f));
    distance = radius / std::sin(std::min(fovY / 2.f, halfX));
    farZ = std::max(farZ, 4.f * distance);
}

}  // namespace proreff
