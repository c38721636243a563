#pragma once
// The navigation-graph figures of SynthHouse buildings, to compare with the real Matterport3D
// ones (the README's "SynthHouse: the embedded world"): viewpoints, edge lengths, degrees, camera
// heights, floors, components.
#include <string>
#include <vector>

#include "core/synthhouse/synth_building.h"
#include "core/world/graph_stats.h"  // quantile

namespace proreff {

struct SynthGraphFigures {
    int buildings = 0;
    std::vector<int> viewpoints;  ///< per building
    std::vector<int> floors;      ///< per building
    std::vector<int> components;  ///< connected components of the unobstructed graph, per building
    std::vector<double> edgeLengths;  ///< every unobstructed link once, metres
    std::vector<int> degrees;         ///< per viewpoint
    double cameraHeightMean = 0;

    double edgeMean() const;
    double edgeMedian() const;
    double edgeP90() const;
    double degreeMean() const;
    double degreeMedian() const;
    double viewpointsMedian() const;
    /// A short table beside the real Matterport3D figures.
    std::string describe() const;
};

/// Figures over a set of buildings (from the unobstructed flags and viewpoint heights).
SynthGraphFigures graphFigures(const std::vector<const SynthBuilding*>& buildings);

}  // namespace proreff
