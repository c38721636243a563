#pragma once
// The semantic annotations of one building: the parts of a Matterport3D `.house` file
// (house_segmentations/<scan>.house, "ASCII 1.1") that the method uses. Indices are the file's
// own 0-based indices; -1 means "none".
#include <Eigen/Core>
#include <string>
#include <vector>

namespace proreff {

struct HouseLevel {
    int index = -1;
    std::string label;
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    Eigen::Vector3d boxMin = Eigen::Vector3d::Zero(), boxMax = Eigen::Vector3d::Zero();
};

struct HouseRegion {
    int index = -1;
    int level = -1;
    std::string label;  ///< Matterport region code: "k" kitchen, "l" living room, "b" bathroom ...
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    Eigen::Vector3d boxMin = Eigen::Vector3d::Zero(), boxMax = Eigen::Vector3d::Zero();
    double height = 0;
};

struct HouseCategory {
    int index = -1;
    int mappingIndex = -1;
    std::string name;  ///< raw category name ("kettle"), '#'-joined words in the file
    int mpcat40Index = -1;
    std::string mpcat40Name;
};

struct HouseObject {
    int index = -1;
    int region = -1;
    int category = -1;
    Eigen::Vector3d center = Eigen::Vector3d::Zero();
    Eigen::Vector3d axis0 = Eigen::Vector3d::UnitX();  ///< oriented box axis directions
    Eigen::Vector3d axis1 = Eigen::Vector3d::UnitY();
    Eigen::Vector3d radii =
        Eigen::Vector3d::Zero();  ///< half extents along axis0, axis1, axis0 x axis1
};

struct HousePanorama {
    std::string name;  ///< the viewpoint's image_id
    int index = -1;
    int region = -1;
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
};

struct House {
    std::string name;
    std::string label;
    Eigen::Vector3d boxMin = Eigen::Vector3d::Zero(), boxMax = Eigen::Vector3d::Zero();
    std::vector<HouseLevel> levels;
    std::vector<HouseRegion> regions;
    std::vector<HouseCategory> categories;
    std::vector<HouseObject> objects;
    std::vector<HousePanorama> panoramas;
};

}  // namespace proreff
