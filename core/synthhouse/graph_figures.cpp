#include "core/synthhouse/graph_figures.h"

#include "core/world/nav_graph.h"

#include <fmt/format.h>

#include <algorithm>
#include <numeric>

namespace proreff {

double SynthGraphFigures::edgeMean() const {
    return edgeLengths.empty()
               ? 0
               : std::accumulate(edgeLengths.begin(), edgeLengths.end(), 0.0) / edgeLengths.size();
}
double SynthGraphFigures::edgeMedian() const {
    return quantile(edgeLengths, 0.5);
}
double SynthGraphFigures::edgeP90() const {
    return quantile(edgeLengths, 0.9);
}
double SynthGraphFigures::degreeMean() const {
    return degrees.empty() ? 0
                           : std::accumulate(degrees.begin(), degrees.end(), 0.0) / degrees.size();
}
double SynthGraphFigures::degreeMedian() const {
    return quantile(std::vector<double>(degrees.begin(), degrees.end()), 0.5);
}
double SynthGraphFigures::viewpointsMedian() const {
    return quantile(std::vector<double>(viewpoints.begin(), viewpoints.end()), 0.5);
}

std::string SynthGraphFigures::describe() const {
    std::vector<int> perFloor(6, 0);
    for (int f : floors) ++perFloor[static_cast<size_t>(std::min(f, 5))];
    std::string s;
    s += fmt::format("| figure | SynthHouse ({} buildings) | real Matterport3D |\n|---|---|---|\n",
                     buildings);
    const auto vq = std::vector<double>(viewpoints.begin(), viewpoints.end());
    s += fmt::format(
        "| viewpoints per building | median {:.0f} (quartiles {:.0f} / {:.0f}) | "
        "median 102 (61 / 153) |\n",
        viewpointsMedian(), quantile(vq, 0.25), quantile(vq, 0.75));
    s += fmt::format("| floors (1/2/3/4) | {} / {} / {} / {} | 31 / 34 / 15 / 7 (+3 with 5) |\n",
                     perFloor[1], perFloor[2], perFloor[3], perFloor[4]);
    s += fmt::format(
        "| edge length | mean {:.2f}, median {:.2f}, p90 {:.2f} m | 2.27, 2.06, 3.83 m |\n",
        edgeMean(), edgeMedian(), edgeP90());
    s += fmt::format("| degree | mean {:.2f}, median {:.0f} | 4.06, 4 |\n", degreeMean(),
                     degreeMedian());
    s += fmt::format("| camera height | mean {:.2f} m | 1.49 m |\n", cameraHeightMean);
    return s;
}

SynthGraphFigures graphFigures(const std::vector<const SynthBuilding*>& buildings) {
    SynthGraphFigures f;
    double heightSum = 0;
    size_t heights = 0;
    for (const SynthBuilding* b : buildings) {
        const NavGraph graph(b->viewpoints);
        ++f.buildings;
        f.viewpoints.push_back(static_cast<int>(b->viewpoints.size()));
        f.floors.push_back(static_cast<int>(b->house.levels.size()));
        f.components.push_back(graph.componentCount());
        const std::vector<double> lengths = graph.edgeLengths();
        f.edgeLengths.insert(f.edgeLengths.end(), lengths.begin(), lengths.end());
        const std::vector<int> degrees = graph.degrees();
        f.degrees.insert(f.degrees.end(), degrees.begin(), degrees.end());
        for (const Viewpoint& v : b->viewpoints) heightSum += v.height, ++heights;
    }
    f.cameraHeightMean = heights ? heightSum / double(heights) : 0;
    return f;
}

}  // namespace proreff
