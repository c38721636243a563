#include "core/world/floors.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace proreff {

namespace {

double floorHeight(const Viewpoint& v) {
    return v.position().z() - v.height;
}

/// A floor: the sorted floor heights of its dense viewpoints.
struct Cluster {
    std::vector<double> values;
    double median() const {
        const size_t m = values.size() / 2;
        return values.size() % 2 ? values[m] : 0.5 * (values[m - 1] + values[m]);
    }
    double distanceTo(double z) const {
        if (z < values.front()) return values.front() - z;
        if (z > values.back()) return z - values.back();
        return 0;
    }
};

std::vector<Cluster> denseClusters(const std::vector<double>& sorted, const FloorOptions& o) {
    const int n = static_cast<int>(sorted.size());
    const int minCount =
        std::max(o.minViewpoints, static_cast<int>(std::ceil(o.minFraction * n - 1e-9)));
    std::vector<Cluster> clusters;
    double last = 0;
    int lo = 0, hi = 0;  // window [lo, hi) of values within neighbourRadius of sorted[i]
    for (int i = 0; i < n; ++i) {
        while (sorted[i] - sorted[lo] > o.neighbourRadius) ++lo;
        while (hi < n && sorted[hi] - sorted[i] <= o.neighbourRadius) ++hi;
        if (hi - lo < minCount) continue;
        if (clusters.empty() || sorted[i] - last > o.neighbourRadius) clusters.emplace_back();
        clusters.back().values.push_back(sorted[i]);
        last = sorted[i];
    }
    if (clusters.empty() && n > 0) clusters.push_back({sorted});
    return clusters;
}

void mergeClose(std::vector<Cluster>& clusters, double mergeDistance) {
    while (clusters.size() > 1) {
        size_t best = 0;
        double bestGap = INFINITY;
        for (size_t k = 0; k + 1 < clusters.size(); ++k) {
            const double gap = clusters[k + 1].median() - clusters[k].median();
            if (gap < bestGap) bestGap = gap, best = k;
        }
        if (bestGap >= mergeDistance) break;
        auto& into = clusters[best].values;
        const auto& from = clusters[best + 1].values;
        into.insert(into.end(), from.begin(), from.end());
        std::sort(into.begin(), into.end());
        clusters.erase(clusters.begin() + static_cast<long>(best) + 1);
    }
}

}  // namespace

std::vector<int> inferFloors(const std::vector<Viewpoint>& viewpoints,
                             const FloorOptions& options) {
    if (viewpoints.empty()) return {};
    std::vector<double> heights;
    for (const Viewpoint& v : viewpoints)
        if (v.included && std::isfinite(floorHeight(v))) heights.push_back(floorHeight(v));
    if (heights.empty())
        for (const Viewpoint& v : viewpoints)
            if (std::isfinite(floorHeight(v))) heights.push_back(floorHeight(v));
    if (heights.empty()) return std::vector<int>(viewpoints.size(), 0);
    std::sort(heights.begin(), heights.end());

    std::vector<Cluster> clusters = denseClusters(heights, options);
    mergeClose(clusters, options.mergeDistance);

    std::vector<int> floors(viewpoints.size(), 0);
    for (size_t i = 0; i < viewpoints.size(); ++i) {
        const double z = floorHeight(viewpoints[i]);
        if (!std::isfinite(z)) continue;
        double best = INFINITY;
        for (size_t k = 0; k < clusters.size(); ++k) {
            const double d = clusters[k].distanceTo(z);
            if (d < best) best = d, floors[i] = static_cast<int>(k);
        }
    }
    return floors;
}

std::vector<int> levelOrder(const House& house) {
    std::vector<int> order(house.levels.size());
    for (size_t k = 0; k < order.size(); ++k) order[k] = int(k);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
        const HouseLevel& la = house.levels[size_t(a)];
        const HouseLevel& lb = house.levels[size_t(b)];
        if (la.boxMin.z() != lb.boxMin.z()) return la.boxMin.z() < lb.boxMin.z();
        return la.position.z() < lb.position.z();
    });
    return order;
}

std::vector<int> floorsFromHouse(const std::vector<Viewpoint>& viewpoints, const House& house) {
    if (house.levels.empty()) return inferFloors(viewpoints);
    std::vector<const HouseLevel*> levels;
    for (int k : levelOrder(house)) levels.push_back(&house.levels[size_t(k)]);
    std::vector<int> floors(viewpoints.size(), 0);
    for (size_t i = 0; i < viewpoints.size(); ++i) {
        const double z = floorHeight(viewpoints[i]);
        double bestInside = INFINITY, bestOutside = INFINITY;
        int inside = -1, outside = 0;
        for (size_t k = 0; k < levels.size(); ++k) {
            const double lo = levels[k]->boxMin.z(), hi = levels[k]->boxMax.z();
            if (z >= lo && z <= hi) {
                if (z - lo < bestInside) bestInside = z - lo, inside = static_cast<int>(k);
            } else {
                const double d = z < lo ? lo - z : z - hi;
                if (d < bestOutside) bestOutside = d, outside = static_cast<int>(k);
            }
        }
        floors[i] = inside >= 0 ? inside : outside;
    }
    return floors;
}

int floorCount(const std::vector<int>& floors) {
    return floors.empty() ? 0 : *std::max_element(floors.begin(), floors.end()) + 1;
}

}  // namespace proreff
