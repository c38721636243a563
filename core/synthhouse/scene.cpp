#include "core/synthhouse/scene.h"

#include <algorithm>

namespace proreff {

std::vector<Rect> subtractRect(const Rect& r, const Rect& h) {
    if (!r.overlaps(h)) return {r};
    std::vector<Rect> out;
    const double hx0 = std::max(r.x0, h.x0), hx1 = std::min(r.x1, h.x1);
    const double hy0 = std::max(r.y0, h.y0), hy1 = std::min(r.y1, h.y1);
    if (hy0 > r.y0) out.push_back({r.x0, r.y0, r.x1, hy0});
    if (hy1 < r.y1) out.push_back({r.x0, hy1, r.x1, r.y1});
    if (hx0 > r.x0) out.push_back({r.x0, hy0, hx0, hy1});
    if (hx1 < r.x1) out.push_back({hx1, hy0, r.x1, hy1});
    return out;
}

Eigen::AlignedBox3d SceneObject::bounds() const {
    Eigen::AlignedBox3d b;
    for (const auto& p : parts) b.extend(p.box);
    return b;
}

Rect SceneObject::footprint() const {
    const auto b = bounds();
    return {b.min().x(), b.min().y(), b.max().x(), b.max().y()};
}

int Scene::add(SceneObject o) {
    objects.push_back(std::move(o));
    return static_cast<int>(objects.size()) - 1;
}

}  // namespace proreff
