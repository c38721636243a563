#include "core/synthhouse/synth_building.h"

#include <cmath>

namespace proreff {

std::vector<CameraView> SynthBuilding::rig(size_t viewpoint, const Intrinsics& k) const {
    std::vector<CameraView> out;
    const Eigen::Vector3d p = viewpoints.at(viewpoint).position();
    for (int cam = 0; cam < 3; ++cam)
        for (int yaw = 0; yaw < 6; ++yaw) {
            CameraView v;
            v.intrinsics = k;
            v.camToWorld = lookPose(p, yaw * M_PI / 3.0, (cam - 1) * M_PI / 6.0);
            out.push_back(v);
        }
    return out;
}

Intrinsics synthIntrinsics(int width, int height) {
    Intrinsics k;
    k.width = width;
    k.height = height;
    // Matterport: fx ~ 1076 at 1280 px wide -> 2 atan(640 / 1076) = 61.5 degrees.
    k.fx = k.fy = 269.0 * width / 320.0;
    k.cx = width / 2.0;
    k.cy = height / 2.0;
    return k;
}

Eigen::Matrix4d synthViewpointPose(const Eigen::Vector3d& position) {
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
    m.block<3, 1>(0, 0) = Eigen::Vector3d(0, -1, 0);
    m.block<3, 1>(0, 1) = Eigen::Vector3d(0, 0, -1);
    m.block<3, 1>(0, 2) = Eigen::Vector3d(1, 0, 0);
    m.block<3, 1>(0, 3) = position;
    return m;
}

}  // namespace proreff
