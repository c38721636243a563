#pragma once
// SynthBuilding: one generated SynthHouse building, the data that the Matterport3D-layout
// writer, the renderer and the challenge generator use.
//
// Viewpoint pose convention (as in the real connectivity files): camera-to-world with an
// OpenCV-style rotation (x right, y down, z forward) looking horizontally along heading 0, which
// is world +x. So the rotation columns are (0,-1,0), (0,0,-1), (1,0,0); the translation is the
// camera position (floor + height). Rig headings turn counter-clockwise (as lookPose's yaw).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "core/geometry/camera.h"
#include "core/geometry/mesh.h"
#include "core/matterport/house.h"
#include "core/world/viewpoint.h"

namespace proreff {

/// One solid piece of an object (for line-of-sight tests).
struct SynthPart {
    Eigen::AlignedBox3d box;
    int object = -1;  ///< house object index
};

/// What the generator knows about each house object beyond the .house fields.
struct SynthObjectInfo {
    int level = 0;
    int support = -1;         ///< house object it rests on (a room's floor for furniture), -1 none
    bool target = false;      ///< a search-target category
    bool structural = false;  ///< wall, floor, ceiling, door, stairs, railing
};

/// Figures of the generation that the tests and reports use.
struct SynthGenerationStats {
    int goalViewpointsAdded = 0;    ///< viewpoints added so that a target is seen from nearby
    int targetsWithoutGoal = 0;     ///< targets no viewpoint sees within 2.5 m (not challengeable)
    int repairViewpointsAdded = 0;  ///< viewpoints added to join graph components
};

struct SynthBuilding {
    std::string scan;                   ///< 11 chars [A-Za-z0-9], derived from the seed
    std::vector<Viewpoint> viewpoints;  ///< included; height ~1.5 m; symmetric link flags
    House house;
    TriangleMesh mesh;  ///< vertex instance id = house object index + 1
    std::vector<SynthPart> parts;
    std::vector<SynthObjectInfo> objectInfo;  ///< one per house object
    std::vector<int> viewpointLevel;          ///< house level of each viewpoint
    std::vector<bool> viewpointOnStairs;      ///< on a stair flight (between two levels)
    SynthGenerationStats stats;

    /// The 18 cameras of a viewpoint: index cam * 6 + yaw, cam 0, 1, 2 = elevation -30, 0,
    /// +30 degrees, yaw 0..5 = headings 0, 60, ..., 300 degrees; built with lookPose.
    std::vector<CameraView> rig(size_t viewpoint, const Intrinsics& k) const;
};

/// SynthHouse image intrinsics: horizontal field of view ~61.5 degrees like Matterport's
/// 1280x1024 images (fx = fy = 269 and the principal point at the centre for 320x256).
Intrinsics synthIntrinsics(int width = 320, int height = 256);

/// The viewpoint pose for a camera at `position` (the convention above).
Eigen::Matrix4d synthViewpointPose(const Eigen::Vector3d& position);

}  // namespace proreff
