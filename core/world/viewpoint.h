#pragma once
// One panorama viewpoint of a building, as in the Matterport3D simulator's connectivity files.
#include <Eigen/Core>
#include <string>
#include <vector>

namespace proreff {

struct Viewpoint {
    std::string id;                                      ///< the file's `image_id`
    Eigen::Matrix4d pose = Eigen::Matrix4d::Identity();  ///< camera-to-world, z up, metres
    bool included = true;                                ///< false = not part of the graph
    double height = 1.5;                                 ///< camera height above the floor, metres
    std::vector<bool> visible;       ///< one per viewpoint of the file, file order
    std::vector<bool> unobstructed;  ///< walkable straight links, file order

    Eigen::Vector3d position() const { return pose.block<3, 1>(0, 3); }
};

}  // namespace proreff
