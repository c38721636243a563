#include "core/synthhouse/view_graph.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <numeric>

#include "core/synthhouse/walk_grid.h"

namespace proreff {

namespace {

constexpr double kRobot = 0.2;  // links: a straight walk keeps this clear of obstacles
constexpr double kComfort = 0.42;

class Builder {
  public:
    Builder(const Scene& s, const GraphOptions& o, const SightFn& sight, Rng& rng)
        : s_(s), o_(o), sight_(sight), rng_(rng) {
        for (int l = 0; l < s.levels; ++l) {
            walk_.push_back(std::make_unique<WalkGrid>(s, l, kRobot));
            comfort_.push_back(std::make_unique<WalkGrid>(s, l, kComfort));
            mainComponent_.push_back(mainComponentOf(l));
        }
    }

    void sample() {
        sampleDoors();
        for (size_t r = 0; r < s_.rooms.size(); ++r)
            if (s_.rooms[r].code != "s") sampleRoom(static_cast<int>(r));
        if (s_.levels > 1) {
            for (int l = 0; l < s_.levels; ++l)
                landing_.push_back(
                    add(s_.landings[static_cast<size_t>(l)], l, stairRoom(l), false));
            for (const StairFlight& f : s_.flights) {
                const int steps = f.rises - 1;
                const double tread = f.lane.width() / steps;
                int prev = landing_[static_cast<size_t>(f.fromLevel)];
                for (int k : {steps / 3, (2 * steps) / 3}) {
                    const int i = std::max(1, k);
                    const double x = f.upPositiveX ? f.lane.x0 + (i - 0.5) * tread
                                                   : f.lane.x1 - (i - 0.5) * tread;
                    const int v = add({x, 0.5 * (f.lane.y0 + f.lane.y1)}, f.fromLevel, f.room, true,
                                      i * f.rise);
                    chain_.emplace_back(prev, v);
                    prev = v;
                }
                chain_.emplace_back(prev, landing_[static_cast<size_t>(f.fromLevel + 1)]);
            }
        }
    }

    void candidates() {
        const size_t n = vps_.size();
        link_.assign(n, std::vector<char>(n, 0));
        for (size_t a = 0; a < n; ++a)
            for (size_t b = a + 1; b < n; ++b) tryLink(a, b);
        for (const auto& [a, b] : chain_)
            setLink(static_cast<size_t>(a), static_cast<size_t>(b), 1);
    }

    void goals(const std::vector<int>& targets, ViewGraph& g) {
        for (int t : targets) {
            const SceneObject& o = s_.objects[static_cast<size_t>(t)];
            const Eigen::Vector3d c = o.bounds().center();
            if (seen(t, c, o.level)) continue;
            if (addGoal(t, c, o.level))
                ++g.goalAdded;
            else
                ++g.targetsWithoutGoal;
        }
    }

    void repair(ViewGraph& g) {
        for (int level = 0; level < s_.levels; ++level)
            for (int guard = 0; guard < 64; ++guard) {
                const std::vector<int> comp = componentsOn(level);
                int mainComp = -1, other = -1;
                const int root =
                    s_.levels > 1 ? landing_[static_cast<size_t>(level)] : firstOn(level);
                if (root < 0) break;
                mainComp = comp[static_cast<size_t>(root)];
                for (size_t v = 0; v < vps_.size(); ++v)
                    if (vps_[v].level == level && !vps_[v].stairs && comp[v] != mainComp) {
                        other = static_cast<int>(v);
                        break;
                    }
                if (other < 0) break;
                g.repairAdded += bridge(other, comp, mainComp);
            }
    }

    ViewGraph finish(ViewGraph g) {
        const size_t n = vps_.size();
        g.viewpoints = vps_;
        g.unobstructed = link_;
        g.visible.assign(n, std::vector<char>(n, 0));
        for (size_t a = 0; a < n; ++a)
            for (size_t b = a + 1; b < n; ++b) {
                bool vis = link_[a][b];
                if (!vis && vps_[a].level == vps_[b].level && !vps_[a].stairs && !vps_[b].stairs &&
                    dist(a, b) <= o_.maxVisible)
                    vis = sight_(vps_[a].camera, vps_[b].camera, -1);
                g.visible[a][b] = g.visible[b][a] = vis;
            }
        return g;
    }

  private:
    static constexpr double kGridSep = 0.6;  // grid viewpoints keep this share of the spacing apart

    int mainComponentOf(int level) const {
        const WalkGrid& w = *walk_[static_cast<size_t>(level)];
        if (s_.levels > 1) return w.componentOf(s_.landings[static_cast<size_t>(level)]);
        const auto& labels = w.components();
        std::vector<int> count;
        for (int l : labels)
            if (l >= 0) {
                if (static_cast<int>(count.size()) <= l)
                    count.resize(static_cast<size_t>(l) + 1, 0);
                ++count[static_cast<size_t>(l)];
            }
        if (count.empty()) return -1;
        return static_cast<int>(std::max_element(count.begin(), count.end()) - count.begin());
    }

    int stairRoom(int level) const {
        for (size_t i = 0; i < s_.rooms.size(); ++i)
            if (s_.rooms[i].level == level && s_.rooms[i].code == "s") return static_cast<int>(i);
        return -1;
    }

    bool usable(const Eigen::Vector2d& p, int level, const Rect& room, bool comfort) const {
        const WalkGrid& w = *walk_[static_cast<size_t>(level)];
        if (!room.contains(p, 0.3)) return false;
        if (comfort && !comfort_[static_cast<size_t>(level)]->free(p)) return false;
        return w.componentOf(p) == mainComponent_[static_cast<size_t>(level)] && w.free(p);
    }

    bool farFromOthers(const Eigen::Vector2d& p, int level, double minDist) const {
        for (const auto& v : vps_)
            if (v.level == level && (v.camera.head<2>() - p).norm() < minDist) return false;
        return true;
    }

    /// Viewpoints in line with every door: on the hallway's centre line on the hallway side and
    /// 1.1-1.6 m inside a room (operators scan on both sides of a doorway).
    void sampleDoors() {
        for (const Door& d : s_.doors) {
            if (!d.frame && !rng_.chance(0.5)) continue;
            const double mid = 0.5 * (d.lo + d.hi);
            for (int room : {d.roomA, d.roomB}) {
                const SceneRoom& rm = s_.rooms[static_cast<size_t>(room)];
                if (rm.code == "s") continue;
                const bool hall = rm.code == "h" || rm.code == "e";
                const Eigen::Vector2d c = rm.rect.center();
                const Eigen::Vector2d at =
                    d.alongY ? Eigen::Vector2d(d.coord, mid) : Eigen::Vector2d(mid, d.coord);
                const Eigen::Vector2d n = d.alongY ? Eigen::Vector2d(c.x() > d.coord ? 1 : -1, 0)
                                                   : Eigen::Vector2d(0, c.y() > d.coord ? 1 : -1);
                const double across = d.alongY ? rm.rect.width() : rm.rect.depth();
                const double want =
                    hall ? 0.5 * across : std::min(rng_.uniform(1.1, 1.6), 0.6 * across);
                if (!farFromOthers(at + n * want, rm.level, hall ? 1.4 : 1.2)) continue;
                bool done = false;
                for (double off : {0.0, 0.15, -0.15, 0.3, -0.3}) {
                    if (done) break;
                    for (double dist : {want, want + 0.2, want - 0.2}) {
                        const Eigen::Vector2d p =
                            at + n * dist + Eigen::Vector2d(n.y(), n.x()) * off;
                        if (usable(p, rm.level, rm.rect, true) && farFromOthers(p, rm.level, 1.0)) {
                            add(p, rm.level, room, false);
                            done = true;
                            break;
                        }
                    }
                }
            }
        }
    }

    void sampleRoom(int r) {
        const SceneRoom& room = s_.rooms[static_cast<size_t>(r)];
        const Rect& q = room.rect;
        const double sp = o_.spacing;
        const int nx = std::max(1, static_cast<int>(std::lround(q.width() / sp)));
        const int ny = std::max(1, static_cast<int>(std::lround(q.depth() / sp)));
        const double cx = q.width() / nx, cy = q.depth() / ny;
        int placed = 0;
        for (const auto& v : vps_) placed += v.room == r;
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i) {
                const Eigen::Vector2d c(q.x0 + (i + 0.5) * cx + rng_.uniform(-0.2, 0.2) * cx,
                                        q.y0 + (j + 0.5) * cy + rng_.uniform(-0.2, 0.2) * cy);
                const double reach = 0.45 * std::min(cx, cy);
                bool done = false;
                for (double rad = 0; rad <= reach + 1e-9 && !done; rad += 0.1) {
                    const int steps = rad == 0 ? 1 : 12;
                    const double phase = rng_.uniform(0, 6.283);
                    for (int k = 0; k < steps && !done; ++k) {
                        const double a = phase + k * 6.283185307 / steps;
                        const Eigen::Vector2d p =
                            c + rad * Eigen::Vector2d(std::cos(a), std::sin(a));
                        if (usable(p, room.level, q, true) &&
                            farFromOthers(p, room.level, kGridSep * sp)) {
                            add(p, room.level, r, false);
                            done = true;
                            ++placed;
                        }
                    }
                }
            }
        if (placed > 0) return;
        // No comfortable spot: the free point of the room farthest from obstacles.
        Eigen::Vector2d best;
        double bestScore = -1;
        for (bool comfort : {true, false}) {
            for (double y = q.y0 + 0.3; y <= q.y1 - 0.3; y += 0.05)
                for (double x = q.x0 + 0.3; x <= q.x1 - 0.3; x += 0.05) {
                    const Eigen::Vector2d p(x, y);
                    if (!usable(p, room.level, q, comfort)) continue;
                    const double score = 10.0 - (p - q.center()).norm();
                    if (score > bestScore) {
                        bestScore = score;
                        best = p;
                    }
                }
            if (bestScore >= 0) break;
        }
        if (bestScore >= 0) add(best, room.level, r, false);
    }

    int add(const Eigen::Vector2d& p, int level, int room, bool stairs, double rise = 0) {
        GraphViewpoint v;
        v.height = std::clamp(rng_.normal(1.49, 0.035), 1.40, 1.60);
        v.level = level;
        v.room = room;
        v.stairs = stairs;
        v.camera = {p.x(), p.y(), s_.floorZ(level) + rise + v.height};
        vps_.push_back(v);
        for (auto& row : link_) row.push_back(0);
        link_.push_back(std::vector<char>(vps_.size(), 0));
        return static_cast<int>(vps_.size()) - 1;
    }

    double dist(size_t a, size_t b) const { return (vps_[a].camera - vps_[b].camera).norm(); }
    void setLink(size_t a, size_t b, char v) { link_[a][b] = link_[b][a] = v; }
    bool walkable(size_t a, size_t b) const {
        const GraphViewpoint &va = vps_[a], &vb = vps_[b];
        if (va.level != vb.level || va.stairs || vb.stairs) return false;
        if (dist(a, b) > o_.maxLink) return false;
        return walk_[static_cast<size_t>(va.level)]->segmentFree(va.camera.head<2>(),
                                                                 vb.camera.head<2>());
    }
    void tryLink(size_t a, size_t b) {
        if (walkable(a, b)) setLink(a, b, 1);
    }
    void linkNew(size_t v) {
        for (size_t o = 0; o < vps_.size(); ++o)
            if (o != v) tryLink(o, v);
    }

    bool seen(int object, const Eigen::Vector3d& c, int level) const {
        for (const auto& v : vps_)
            if (v.level == level && (v.camera - c).norm() <= o_.goalDistance &&
                sight_(v.camera, c, object))
                return true;
        return false;
    }

    bool addGoal(int object, const Eigen::Vector3d& c, int level) {
        const WalkGrid& w = *walk_[static_cast<size_t>(level)];
        std::vector<Eigen::Vector2d> cands;
        for (double dy = -2.3; dy <= 2.3; dy += 0.1)
            for (double dx = -2.3; dx <= 2.3; dx += 0.1) {
                const Eigen::Vector2d p(c.x() + dx, c.y() + dy);
                if (std::hypot(dx, dy) > 2.2 || !w.free(p)) continue;
                if (w.componentOf(p) != mainComponent_[static_cast<size_t>(level)]) continue;
                cands.push_back(p);
            }
        // Prefer comfortable spots, then nearer ones.
        std::vector<double> score(cands.size());
        const WalkGrid& comfort = *comfort_[static_cast<size_t>(level)];
        for (size_t i = 0; i < cands.size(); ++i)
            score[i] = (cands[i] - c.head<2>()).norm() + (comfort.free(cands[i]) ? 0.0 : 3.0) +
                       rng_.uniform(0, 0.3);
        std::vector<size_t> order(cands.size());
        std::iota(order.begin(), order.end(), 0);
        std::sort(order.begin(), order.end(),
                  [&](size_t a, size_t b) { return score[a] < score[b]; });
        const double h = 1.49;
        int tried = 0;
        for (size_t i : order) {
            const Eigen::Vector2d& p = cands[i];
            const Eigen::Vector3d cam(p.x(), p.y(), s_.floorZ(level) + h);
            if ((cam - c).norm() > o_.goalDistance - 0.05) continue;
            if (!farFromOthers(p, level, 0.5)) continue;
            if (++tried > 120) break;
            if (!sight_(cam, c, object)) continue;
            int room = -1;
            for (size_t r = 0; r < s_.rooms.size(); ++r)
                if (s_.rooms[r].level == level && s_.rooms[r].rect.contains(p))
                    room = static_cast<int>(r);
            const int v = add(p, level, room, false);
            vps_[static_cast<size_t>(v)].height = h;
            vps_[static_cast<size_t>(v)].camera = cam;
            linkNew(static_cast<size_t>(v));
            bool linked = false;
            for (size_t o = 0; o < vps_.size(); ++o)
                linked = linked || link_[static_cast<size_t>(v)][o];
            if (linked) return true;
            removeLast();
        }
        return false;
    }

    void removeLast() {
        vps_.pop_back();
        link_.pop_back();
        for (auto& row : link_) row.pop_back();
    }

    int firstOn(int level) const {
        for (size_t v = 0; v < vps_.size(); ++v)
            if (vps_[v].level == level && !vps_[v].stairs) return static_cast<int>(v);
        return -1;
    }

    std::vector<int> componentsOn(int level) const {
        const size_t n = vps_.size();
        std::vector<int> comp(n, -1);
        int next = 0;
        for (size_t s = 0; s < n; ++s) {
            if (vps_[s].level != level || comp[s] >= 0) continue;
            std::vector<size_t> stack{s};
            comp[s] = next;
            while (!stack.empty()) {
                const size_t a = stack.back();
                stack.pop_back();
                for (size_t b = 0; b < n; ++b)
                    if (link_[a][b] && vps_[b].level == level && comp[b] < 0) {
                        comp[b] = next;
                        stack.push_back(b);
                    }
            }
            ++next;
        }
        return comp;
    }

    /// Adds viewpoints along a grid path from `from` to the main component; returns how many.
    int bridge(int from, const std::vector<int>& comp, int mainComp) {
        const int level = vps_[static_cast<size_t>(from)].level;
        const WalkGrid& w = *walk_[static_cast<size_t>(level)];
        std::vector<char> goalCell(static_cast<size_t>(w.cellCount()), 0);
        for (size_t v = 0; v < vps_.size(); ++v)
            if (vps_[v].level == level && comp[v] == mainComp && !vps_[v].stairs) {
                const int c = w.cellOf(vps_[v].camera.head<2>());
                if (c >= 0) goalCell[static_cast<size_t>(c)] = 1;
            }
        const auto path = w.path(vps_[static_cast<size_t>(from)].camera.head<2>(),
                                 [&](int c) { return goalCell[static_cast<size_t>(c)] != 0; });
        if (path.size() < 2) {
            // Unreachable on the grid (should not happen): link to the nearest main viewpoint.
            size_t best = 0;
            double bestD = 1e18;
            for (size_t v = 0; v < vps_.size(); ++v)
                if (vps_[v].level == level && comp[v] == mainComp &&
                    dist(v, static_cast<size_t>(from)) < bestD) {
                    bestD = dist(v, static_cast<size_t>(from));
                    best = v;
                }
            setLink(best, static_cast<size_t>(from), 1);
            return 0;
        }
        int added = 0;
        Eigen::Vector2d cur = path.front();
        size_t i = 0;
        int prev = from;
        while (true) {
            size_t j = i + 1;
            for (size_t k = path.size() - 1; k > i; --k)
                if ((path[k] - cur).norm() <= 3.0 && w.segmentFree(cur, path[k])) {
                    j = k;
                    break;
                }
            if (j == path.size() - 1) {
                // Link to the main viewpoint at the path's end.
                for (size_t v = 0; v < vps_.size(); ++v)
                    if (vps_[v].level == level && !vps_[v].stairs &&
                        w.cellOf(vps_[v].camera.head<2>()) == w.cellOf(path.back())) {
                        setLink(static_cast<size_t>(prev), v, 1);
                        break;
                    }
                break;
            }
            int room = -1;
            for (size_t r = 0; r < s_.rooms.size(); ++r)
                if (s_.rooms[r].level == level && s_.rooms[r].rect.contains(path[j]))
                    room = static_cast<int>(r);
            const int v = add(path[j], level, room, false);
            linkNew(static_cast<size_t>(v));
            setLink(static_cast<size_t>(prev), static_cast<size_t>(v), 1);
            ++added;
            prev = v;
            cur = path[j];
            i = j;
        }
        return added;
    }

    const Scene& s_;
    const GraphOptions& o_;
    const SightFn& sight_;
    Rng& rng_;
    std::vector<std::unique_ptr<WalkGrid>> walk_, comfort_;
    std::vector<int> mainComponent_;
    std::vector<GraphViewpoint> vps_;
    std::vector<std::vector<char>> link_;
    std::vector<int> landing_;
    std::vector<std::pair<int, int>> chain_;
};

}  // namespace

ViewGraph buildViewGraph(const Scene& scene, const std::vector<int>& targets, const SightFn& sight,
                         const GraphOptions& options, Rng& rng) {
    Builder b(scene, options, sight, rng);
    ViewGraph g;
    b.sample();
    b.candidates();
    b.goals(targets, g);
    b.repair(g);
    return b.finish(std::move(g));
}

}  // namespace proreff
