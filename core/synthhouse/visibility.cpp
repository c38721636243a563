#include "core/synthhouse/visibility.h"

#include <algorithm>
#include <cmath>

namespace proreff {

bool segmentHitsBox(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                    const Eigen::AlignedBox3d& box) {
    double t0 = 0, t1 = 1;
    const Eigen::Vector3d d = b - a;
    for (int i = 0; i < 3; ++i) {
        if (std::abs(d[i]) < 1e-12) {
            if (a[i] < box.min()[i] || a[i] > box.max()[i]) return false;
            continue;
        }
        double ta = (box.min()[i] - a[i]) / d[i], tb = (box.max()[i] - a[i]) / d[i];
        if (ta > tb) std::swap(ta, tb);
        t0 = std::max(t0, ta);
        t1 = std::min(t1, tb);
        if (t0 > t1) return false;
    }
    return true;
}

bool lineOfSight(const std::vector<SynthPart>& parts, const Eigen::Vector3d& a,
                 const Eigen::Vector3d& b, int ignoreObject) {
    const Eigen::Vector3d lo = a.cwiseMin(b), hi = a.cwiseMax(b);
    for (const SynthPart& p : parts) {
        if (p.object == ignoreObject) continue;
        if ((p.box.min().array() > hi.array()).any() || (p.box.max().array() < lo.array()).any())
            continue;
        if (segmentHitsBox(a, b, p.box)) return false;
    }
    return true;
}

std::vector<int> visibleFromViewpoints(const SynthBuilding& b, int object, double maxDistance) {
    std::vector<int> out;
    if (object < 0 || object >= static_cast<int>(b.house.objects.size())) return out;
    const Eigen::Vector3d c = b.house.objects[static_cast<size_t>(object)].center;
    const int level = b.objectInfo[static_cast<size_t>(object)].level;
    for (size_t v = 0; v < b.viewpoints.size(); ++v) {
        if (b.viewpointLevel[v] != level) continue;
        const Eigen::Vector3d p = b.viewpoints[v].position();
        if ((p - c).norm() > maxDistance) continue;
        if (lineOfSight(b.parts, p, c, object)) out.push_back(static_cast<int>(v));
    }
    return out;
}

}  // namespace proreff
