#include "core/world/graph_stats.h"

#include <algorithm>
#include <numeric>
#include <set>
#include <stdexcept>

#include "core/world/nav_graph.h"

namespace proreff {

namespace {
double mean(const std::vector<double>& values) {
    return values.empty() ? 0.0
                          : std::accumulate(values.begin(), values.end(), 0.0) /
                                static_cast<double>(values.size());
}
}  // namespace

double quantile(std::vector<double> values, double q) {
    if (values.empty()) return 0;
    std::sort(values.begin(), values.end());
    const double position = std::clamp(q, 0.0, 1.0) * static_cast<double>(values.size() - 1);
    const size_t below = static_cast<size_t>(position);
    const size_t above = std::min(below + 1, values.size() - 1);
    const double t = position - static_cast<double>(below);
    return values[below] + t * (values[above] - values[below]);
}

GraphStats computeGraphStats(const std::string& scan, const std::vector<Viewpoint>& viewpoints,
                             const std::vector<int>& floorsPerViewpoint) {
    if (floorsPerViewpoint.size() != viewpoints.size())
        throw std::invalid_argument("computeGraphStats: one floor per viewpoint expected");
    const NavGraph graph(viewpoints);
    GraphStats s;
    s.scan = scan;
    s.viewpoints = static_cast<int>(viewpoints.size());
    s.included = graph.nodeCount();
    s.edges = graph.edgeCount();
    s.components = graph.componentCount();
    s.asymmetricPairs = graph.asymmetricPairs();

    std::set<int> floors;
    std::vector<double> heights;
    for (size_t i = 0; i < viewpoints.size(); ++i) {
        if (!viewpoints[i].included) continue;
        floors.insert(floorsPerViewpoint[i]);
        heights.push_back(viewpoints[i].height);
    }
    s.floors = static_cast<int>(floors.size());
    s.meanHeight = mean(heights);

    s.edgeLengths = graph.edgeLengths();
    s.meanEdge = mean(s.edgeLengths);
    s.medianEdge = quantile(s.edgeLengths, 0.5);
    s.p90Edge = quantile(s.edgeLengths, 0.9);

    std::vector<double> degrees;
    for (int d : graph.degrees()) degrees.push_back(d);
    s.meanDegree = mean(degrees);
    s.medianDegree = quantile(degrees, 0.5);
    return s;
}

GraphStatsSummary summarizeGraphStats(const std::vector<GraphStats>& stats) {
    GraphStatsSummary out;
    out.buildings = static_cast<int>(stats.size());
    if (stats.empty()) return out;
    std::vector<double> included, medianDegrees, allEdges;
    long nodes = 0, edges = 0;
    double heightSum = 0;
    for (const GraphStats& s : stats) {
        included.push_back(s.included);
        medianDegrees.push_back(s.medianDegree);
        allEdges.insert(allEdges.end(), s.edgeLengths.begin(), s.edgeLengths.end());
        nodes += s.included;
        edges += s.edges;
        heightSum += s.meanHeight * s.included;
        ++out.floorHistogram[s.floors];
        if (s.components > 1) ++out.multiComponentBuildings;
    }
    out.medianIncluded = quantile(included, 0.5);
    out.q1Included = quantile(included, 0.25);
    out.q3Included = quantile(included, 0.75);
    out.minIncluded = static_cast<int>(*std::min_element(included.begin(), included.end()));
    out.maxIncluded = static_cast<int>(*std::max_element(included.begin(), included.end()));
    out.meanEdge = mean(allEdges);
    out.medianEdge = quantile(allEdges, 0.5);
    out.p90Edge = quantile(allEdges, 0.9);
    out.meanDegree = nodes ? 2.0 * static_cast<double>(edges) / static_cast<double>(nodes) : 0;
    out.medianOfMedianDegree = quantile(medianDegrees, 0.5);
    out.meanHeight = nodes ? heightSum / static_cast<double>(nodes) : 0;
    return out;
}

}  // namespace proreff
