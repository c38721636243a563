#pragma once
// Pinhole cameras in the Matterport3D conventions.
//
// World frame: z up, metres. Camera-to-world extrinsics of the 18 rig images (.conf files) use the
// Matterport "OpenGL" camera axes: x right, y up, the camera looks along -z. Pixel (u, v) has its
// origin at the top-left corner, v grows downwards. Depth is the distance along the optical axis.
#include <Eigen/Core>
#include <optional>

namespace proreff {

struct Intrinsics {
    int width = 0;
    int height = 0;
    double fx = 0, fy = 0, cx = 0, cy = 0;

    /// The same camera seen through an image resized to (w, h).
    Intrinsics scaled(int w, int h) const;
};

struct CameraView {
    Intrinsics intrinsics;
    Eigen::Matrix4d camToWorld = Eigen::Matrix4d::Identity();
};

/// The world point seen at pixel centre (u, v) (continuous pixel coordinates) at the given
/// axial depth in metres.
Eigen::Vector3d unproject(const CameraView& cam, double u, double v, double depth);

/// Projects a world point; nullopt when behind the camera. Returns (u, v, depth).
std::optional<Eigen::Vector3d> project(const CameraView& cam, const Eigen::Vector3d& world);

/// Camera-to-world matrix of a camera at `position` looking along heading `yaw` (radians,
/// counter-clockwise from +x in the world xy plane) and `elevation` (radians, positive up).
Eigen::Matrix4d lookPose(const Eigen::Vector3d& position, double yaw, double elevation);

}  // namespace proreff
