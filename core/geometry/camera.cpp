#include "core/geometry/camera.h"

#include <Eigen/Geometry>
#include <cmath>

namespace proreff {

Intrinsics Intrinsics::scaled(int w, int h) const {
    Intrinsics s = *this;
    const double sx = static_cast<double>(w) / width, sy = static_cast<double>(h) / height;
    s.width = w;
    s.height = h;
    s.fx *= sx;
    s.cx *= sx;
    s.fy *= sy;
    s.cy *= sy;
    return s;
}

Eigen::Vector3d unproject(const CameraView& cam, double u, double v, double depth) {
    const Intrinsics& k = cam.intrinsics;
    const Eigen::Vector4d pc((u - k.cx) / k.fx * depth, -(v - k.cy) / k.fy * depth, -depth, 1.0);
    return (cam.camToWorld * pc).head<3>();
}

std::optional<Eigen::Vector3d> project(const CameraView& cam, const Eigen::Vector3d& world) {
    const Eigen::Vector4d pc = cam.camToWorld.inverse() * world.homogeneous();
    const double depth = -pc.z();
    if (depth <= 1e-9) return std::nullopt;
    const Intrinsics& k = cam.intrinsics;
    return Eigen::Vector3d(k.cx + k.fx * pc.x() / depth, k.cy - k.fy * pc.y() / depth, depth);
}

Eigen::Matrix4d lookPose(const Eigen::Vector3d& position, double yaw, double elevation) {
    const Eigen::Vector3d forward(std::cos(elevation) * std::cos(yaw),
                                  std::cos(elevation) * std::sin(yaw), std::sin(elevation));
    const Eigen::Vector3d right = forward.cross(Eigen::Vector3d::UnitZ()).normalized();
    const Eigen::Vector3d up = right.cross(forward);
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
    m.block<3, 1>(0, 0) = right;
    m.block<3, 1>(0, 1) = up;
    m.block<3, 1>(0, 2) = -forward;
    m.block<3, 1>(0, 3) = position;
    return m;
}

}  // namespace proreff
