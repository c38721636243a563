#pragma once
// Summary figures of one building's navigation graph (what `proreff info` prints), and of a set
// of buildings (pooled over all their edges / nodes), for comparing SynthHouse with real data.
#include <map>
#include <string>
#include <vector>

#include "core/world/viewpoint.h"

namespace proreff {

struct GraphStats {
    std::string scan;
    int viewpoints = 0;       ///< in the file
    int included = 0;         ///< graph nodes
    int edges = 0;            ///< undirected
    int components = 0;       ///< connected components of the graph
    int asymmetricPairs = 0;  ///< included pairs with disagreeing `unobstructed` flags
    int floors = 0;           ///< distinct floors among the included viewpoints
    double meanEdge = 0, medianEdge = 0, p90Edge = 0;  ///< metres; 0 without edges
    double meanDegree = 0, medianDegree = 0;           ///< over included viewpoints
    double meanHeight = 0;            ///< camera height above the floor, included viewpoints
    std::vector<double> edgeLengths;  ///< every edge's length, for pooled figures
};

/// `floorsPerViewpoint` is one floor index per viewpoint in file order (inferFloors() or
/// floorsFromHouse()); throws std::invalid_argument when its size differs from viewpoints'.
GraphStats computeGraphStats(const std::string& scan, const std::vector<Viewpoint>& viewpoints,
                             const std::vector<int>& floorsPerViewpoint);

struct GraphStatsSummary {
    int buildings = 0;
    /// Included viewpoints per building: median, quartiles (linear interpolation), min, max.
    double medianIncluded = 0, q1Included = 0, q3Included = 0;
    int minIncluded = 0, maxIncluded = 0;
    std::map<int, int> floorHistogram;                 ///< floors -> number of buildings
    int multiComponentBuildings = 0;                   ///< buildings with more than one component
    double meanEdge = 0, medianEdge = 0, p90Edge = 0;  ///< pooled over all edges
    double meanDegree = 0;                             ///< pooled: 2 * edges / included
    double medianOfMedianDegree = 0;                   ///< median of the buildings' median degrees
    double meanHeight = 0;                             ///< pooled over included viewpoints
};

GraphStatsSummary summarizeGraphStats(const std::vector<GraphStats>& stats);

/// The q-quantile (0..1) of `values` by linear interpolation between order statistics (NumPy's
/// default); 0 for an empty list.
double quantile(std::vector<double> values, double q);

}  // namespace proreff
