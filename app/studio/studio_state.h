#pragma once
// The studio's view state: camera, layers, floor filter, the colouring's name, query and pick.
// Plain data; the colourings' quantities (app/studio/point_quantity.h) own values, maps and ranges.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry/view_math.h"

namespace proreff::app {

struct Layers {
    bool mesh = false, points = true, graph = false, cells = false, objects = false, labels = false;
};

/// The layer names scripts and the UI use: "mesh", "points", "graph", "cells", "objects",
/// "labels". Returns nullptr for an unknown name.
bool* layerByName(Layers& layers, const std::string& name);
std::vector<std::string> layerNames();

struct PickedPoint {
    size_t index = 0;
    Eigen::Vector3f position = Eigen::Vector3f::Zero();
    std::string viewpoint;  ///< id of the viewpoint that saw it
};

struct StudioState {
    OrbitCamera camera;
    Layers layers;
    int floor = -1;          ///< -1: all floors
    bool cutCeiling = true;  ///< hide points above floor base + cutHeight (open view from above)
    float cutHeight = 2.1f;  ///< metres. Default 2.1.
    /// The shown colouring's name (app/studio/coloring.h; each mode lists its own, a mode
    /// without it shows its first). Default "pca".
    std::string color = "pca";
    float pointSize = 2.f;
    float radius = 3.f;  ///< metres around a pick where the field is queried. Default 3.
    /// The last typed object name: the cells colouring scores for it, and the similarity shows
    /// it unless similarityOfPick.
    std::string queryText;
    bool similarityOfPick = false;  ///< the similarity is to the picked point's embedding
    int level = 0;                  ///< context level of the cells colouring (index into the radii)
    std::optional<PickedPoint> pick;
    bool ui = true;
    bool help = false;  ///< the keyboard shortcuts overlay (F1, H)
    bool quit = false;
    std::string message;  ///< last notice shown in the status bar
};

}  // namespace proreff::app
