#include "core/synthhouse/walk_grid.h"

#include <algorithm>
#include <cmath>
#include <deque>

#include "core/synthhouse/catalogue.h"

namespace proreff {

WalkGrid::WalkGrid(const Scene& s, int level, double radius, double cell) : cell_(cell) {
    nx_ = static_cast<int>(std::ceil(s.width / cell));
    ny_ = static_cast<int>(std::ceil(s.depth / cell));
    blocked_.assign(static_cast<size_t>(nx_ * ny_), 0);
    const Catalogue& cat = synthCatalogue();
    const int floorCat = cat.categoryIndex("floor"), ceilCat = cat.categoryIndex("ceiling");
    const double zf = s.floorZ(level);
    auto block = [&](const Rect& r) {
        const int i0 = std::max(0, static_cast<int>(std::floor(r.x0 / cell - 0.5)));
        const int i1 = std::min(nx_ - 1, static_cast<int>(std::ceil(r.x1 / cell)));
        const int j0 = std::max(0, static_cast<int>(std::floor(r.y0 / cell - 0.5)));
        const int j1 = std::min(ny_ - 1, static_cast<int>(std::ceil(r.y1 / cell)));
        for (int j = j0; j <= j1; ++j)
            for (int i = i0; i <= i1; ++i)
                if (r.contains(cellCenter(j * nx_ + i)))
                    blocked_[static_cast<size_t>(j * nx_ + i)] = 1;
    };
    for (const SceneObject& o : s.objects) {
        if (o.level != level || o.category == floorCat || o.category == ceilCat) continue;
        for (const Part& p : o.parts) {
            if (p.box.max().z() < zf + 0.03 || p.box.min().z() > zf + 1.8) continue;
            block(Rect{p.box.min().x(), p.box.min().y(), p.box.max().x(), p.box.max().y()}.grown(
                radius));
        }
    }
    for (const Rect& h : s.holes[static_cast<size_t>(level)]) block(h.grown(radius));
    // The outer walls already block the border; keep the outermost band blocked as well.
    block(Rect{-1, -1, s.width + 1, radius});
    block(Rect{-1, s.depth - radius, s.width + 1, s.depth + 1});
    block(Rect{-1, -1, radius, s.depth + 1});
    block(Rect{s.width - radius, -1, s.width + 1, s.depth + 1});
}

int WalkGrid::cellOf(const Eigen::Vector2d& p) const {
    const int i = static_cast<int>(std::floor(p.x() / cell_));
    const int j = static_cast<int>(std::floor(p.y() / cell_));
    if (i < 0 || j < 0 || i >= nx_ || j >= ny_) return -1;
    return j * nx_ + i;
}

Eigen::Vector2d WalkGrid::cellCenter(int c) const {
    return {(c % nx_ + 0.5) * cell_, (c / nx_ + 0.5) * cell_};
}

bool WalkGrid::segmentFree(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
    const double len = (b - a).norm();
    const int n = std::max(1, static_cast<int>(std::ceil(len / (0.25 * cell_))));
    for (int k = 0; k <= n; ++k)
        if (!free(a + (b - a) * (static_cast<double>(k) / n))) return false;
    return true;
}

const std::vector<int>& WalkGrid::components() const {
    if (!labels_.empty()) return labels_;
    labels_.assign(blocked_.size(), -1);
    int next = 0;
    std::deque<int> q;
    for (int start = 0; start < nx_ * ny_; ++start) {
        if (blocked_[static_cast<size_t>(start)] || labels_[static_cast<size_t>(start)] >= 0)
            continue;
        labels_[static_cast<size_t>(start)] = next;
        q.push_back(start);
        while (!q.empty()) {
            const int c = q.front();
            q.pop_front();
            const int i = c % nx_, j = c / nx_;
            for (int dj = -1; dj <= 1; ++dj)
                for (int di = -1; di <= 1; ++di) {
                    const int a = i + di, b = j + dj;
                    if (a < 0 || b < 0 || a >= nx_ || b >= ny_) continue;
                    const int n = b * nx_ + a;
                    if (blocked_[static_cast<size_t>(n)] || labels_[static_cast<size_t>(n)] >= 0)
                        continue;
                    labels_[static_cast<size_t>(n)] = next;
                    q.push_back(n);
                }
        }
        ++next;
    }
    return labels_;
}

int WalkGrid::componentOf(const Eigen::Vector2d& p) const {
    const int c = cellOf(p);
    if (!freeCell(c)) return -1;
    return components()[static_cast<size_t>(c)];
}

std::vector<Eigen::Vector2d> WalkGrid::path(const Eigen::Vector2d& from,
                                            const std::function<bool(int)>& goal) const {
    const int start = cellOf(from);
    if (!freeCell(start)) return {};
    std::vector<int> parent(blocked_.size(), -2);
    std::deque<int> q{start};
    parent[static_cast<size_t>(start)] = -1;
    int found = -1;
    while (!q.empty() && found < 0) {
        const int c = q.front();
        q.pop_front();
        if (c != start && goal(c)) {
            found = c;
            break;
        }
        const int i = c % nx_, j = c / nx_;
        for (int dj = -1; dj <= 1; ++dj)
            for (int di = -1; di <= 1; ++di) {
                const int a = i + di, b = j + dj;
                if ((di == 0 && dj == 0) || a < 0 || b < 0 || a >= nx_ || b >= ny_) continue;
                const int n = b * nx_ + a;
                if (blocked_[static_cast<size_t>(n)] || parent[static_cast<size_t>(n)] != -2)
                    continue;
                // No corner cutting between two blocked cells.
                if (di != 0 && dj != 0 &&
                    (blocked_[static_cast<size_t>(j * nx_ + a)] ||
                     blocked_[static_cast<size_t>(b * nx_ + i)]))
                    continue;
                parent[static_cast<size_t>(n)] = c;
                q.push_back(n);
            }
    }
    if (found < 0) return {};
    std::vector<Eigen::Vector2d> out;
    for (int c = found; c >= 0; c = parent[static_cast<size_t>(c)]) out.push_back(cellCenter(c));
    std::reverse(out.begin(), out.end());
    out.front() = from;
    return out;
}

}  // namespace proreff
