#pragma once
// GL-free view and projection matrices (column vectors, OpenGL clip conventions: the camera looks
// along -z, clip z in [-w, w]) and an orbit camera for overviews of a z-up world.
#include <Eigen/Core>

#include "core/geometry/camera.h"

namespace proreff {

/// World-to-camera matrix of an eye looking at target; `up` must not be parallel to the view.
Eigen::Matrix4f lookAt(const Eigen::Vector3f& eye, const Eigen::Vector3f& target,
                       const Eigen::Vector3f& up = Eigen::Vector3f::UnitZ());

/// Symmetric perspective projection; fovY in radians, aspect = width / height.
Eigen::Matrix4f perspective(float fovY, float aspect, float nearZ, float farZ);

/// Orthographic projection of the view-space box [left, right] x [bottom, top] x [-near, -far].
Eigen::Matrix4f orthographic(float left, float right, float bottom, float top, float nearZ,
                             float farZ);

/// The projection of a pinhole camera such that window coordinates equal project()'s (u, v)
/// (pixel centres at +0.5). With rowsTopDown, GL row 0 is image row 0 (v grows with the GL row,
/// which mirrors the winding); otherwise GL's usual bottom-up rows (row 0 = image row height-1).
Eigen::Matrix4f projectionFromIntrinsics(const Intrinsics& k, float nearZ, float farZ,
                                         bool rowsTopDown = false);

/// World-to-camera matrix of a CameraView: inverse(camToWorld) (the axes already are GL's).
Eigen::Matrix4f viewMatrix(const CameraView& cam);

/// An orbit camera around a target in a z-up world.
struct OrbitCamera {
    Eigen::Vector3f target = Eigen::Vector3f::Zero();
    float distance = 10.f;  ///< metres from the target; kept >= 0.01
    float yaw = 0.8f;       ///< radians, counter-clockwise from +x, of the eye seen from target
    float pitch = 0.6f;     ///< radians above the horizon; kept within +-1.55
    float fovY = 0.8f;      ///< radians (perspective); orthographic shows the same height
    bool orthographic = false;
    float nearZ = 0.05f, farZ = 1000.f;

    Eigen::Vector3f eye() const;
    Eigen::Matrix4f view() const;
    Eigen::Matrix4f projection(float aspect) const;
    /// Turns the eye around the target (radians).
    void orbit(float dYaw, float dPitch);
    /// Multiplies the distance by factor (> 0).
    void zoom(float factor);
    /// Moves the target in the view plane by fractions of the visible height.
    void pan(float dx, float dy);
    /// Centres on an axis-aligned box and backs off until it fits a view of width / height
    /// `aspect` (default 1): the narrower of the two fields of view decides.
    void frame(const Eigen::Vector3f& boxMin, const Eigen::Vector3f& boxMax, float aspect = 1.f);
};

}  // namespace proreff
