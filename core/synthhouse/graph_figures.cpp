#include "core/synthhouse/graph_figures.h"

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
    double hsum = 0;
    size_t hn = 0;
    for (const SynthBuilding* b : buildings) {
        ++f.buildings;
        const size_t n = b->viewpoints.size();
        f.viewpoints.push_back(static_cast<int>(n));
        f.floors.push_back(static_cast<int>(b->house.levels.size()));
        std::vector<int> comp(n, -1);
        int comps = 0;
        for (size_t s = 0; s < n; ++s) {
            if (comp[s] >= 0) continue;
            std::vector<size_t> st{s};
            comp[s] = comps;
            while (!st.empty()) {
                const size_t a = st.back();
                st.pop_back();
                for (size_t c = 0; c < n; ++c)
                    if (b->viewpoints[a].unobstructed[c] && comp[c] < 0) {
                        comp[c] = comps;
                        st.push_back(c);
                    }
            }
            ++comps;
        }
        f.components.push_back(comps);
        for (size_t a = 0; a < n; ++a) {
            int deg = 0;
            for (size_t c = 0; c < n; ++c)
                if (b->viewpoints[a].unobstructed[c]) {
                    ++deg;
                    if (c > a)
                        f.edgeLengths.push_back(
                            (b->viewpoints[a].position() - b->viewpoints[c].position()).norm());
                }
            f.degrees.push_back(deg);
            hsum += b->viewpoints[a].height;
            ++hn;
        }
    }
    f.cameraHeightMean = hn ? hsum / hn : 0;
    return f;
}

}  // namespace proreff
