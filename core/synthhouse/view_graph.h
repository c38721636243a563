#pragma once
// The viewpoint graph of a SynthHouse building: viewpoints on free floor about `spacing` apart
// (in line with every door, then a jittered grid per room, away from walls and furniture), a
// landing viewpoint per floor and two on every stair flight. Unobstructed links are every
// straight walkable line up to maxLink keeping 0.2 m clear of obstacles (not thinned: with ~2 m
// spacing this gives the real graphs' edge lengths and degrees); extra viewpoints go where a
// target would not be seen from nearby or where a floor's graph would fall apart. Visible links
// are lines of sight at camera height.
#include <Eigen/Core>
#include <functional>
#include <vector>

#include "core/synthhouse/scene.h"
#include "core/util/rng.h"

namespace proreff {

struct GraphViewpoint {
    Eigen::Vector3d camera = Eigen::Vector3d::Zero();  ///< camera position, world
    double height = 1.5;                               ///< camera height above its floor
    int level = 0;
    int room = -1;  ///< scene room
    bool stairs = false;
};

struct ViewGraph {
    std::vector<GraphViewpoint> viewpoints;
    std::vector<std::vector<char>> unobstructed;  ///< symmetric
    std::vector<std::vector<char>> visible;       ///< symmetric, includes unobstructed
    int goalAdded = 0, repairAdded = 0, targetsWithoutGoal = 0;
};

/// Line-of-sight predicate between two world points, ignoring one object (-1 none).
using SightFn = std::function<bool(const Eigen::Vector3d&, const Eigen::Vector3d&, int)>;

struct GraphOptions {
    double spacing = 2.0;       ///< grid spacing of the viewpoints
    double maxLink = 4.8;       ///< longest unobstructed link
    double maxVisible = 15.0;   ///< longest visible link
    double goalDistance = 2.5;  ///< a target must be seen from a viewpoint this close
};

/// Builds the graph; `targets` = scene objects that must get a goal viewpoint.
ViewGraph buildViewGraph(const Scene& scene, const std::vector<int>& targets, const SightFn& sight,
                         const GraphOptions& options, Rng& rng);

}  // namespace proreff
