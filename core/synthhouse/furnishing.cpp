#include "core/synthhouse/furnishing.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <optional>

#include "core/synthhouse/catalogue.h"
#include "core/synthhouse/object_shapes.h"

namespace proreff {

namespace {

constexpr double kSkin = 0.05;
constexpr double kRobot = 0.25;

Eigen::Vector2d sideFacing(int side) {
    switch (side) {
        case 0:
            return {0, 1};
        case 1:
            return {0, -1};
        case 2:
            return {1, 0};
        default:
            return {-1, 0};
    }
}

class Furnisher {
  public:
    Furnisher(Scene& s, int room, Rng& rng)
        : s_(s), room_(room), rng_(rng), cat_(synthCatalogue()) {
        const Rect& r = s.rooms[static_cast<size_t>(room)].rect;
        inner_ = {r.x0 + kSkin, r.y0 + kSkin, r.x1 - kSkin, r.y1 - kSkin};
        keepOut_ = doorZones(s, room);
        level_ = s.rooms[static_cast<size_t>(room)].level;
        for (const Rect& h : s.holes[static_cast<size_t>(level_)]) keepOut_.push_back(h);
    }

    const Rect& inner() const { return inner_; }
    double wallLength(int side) const { return side < 2 ? inner_.width() : inner_.depth(); }

    Eigen::Vector3d sized(const std::string& category, Eigen::Vector3d scale = {1, 1, 1}) {
        const CategoryInfo& c = cat_.category(category);
        Eigen::Vector3d s = c.size.cwiseProduct(scale);
        const double k = 1.0 + rng_.uniform(-c.sizeJitter, c.sizeJitter);
        for (int i = 0; i < 3; ++i) s[i] *= k * (1.0 + rng_.uniform(-0.3, 0.3) * c.sizeJitter);
        return s;
    }

    /// Places the object with its footprint centred at c; -1 when it collides or blocks.
    int at(const std::string& category, const Eigen::Vector3d& size, const Eigen::Vector2d& c,
           const Eigen::Vector2d& facing, int ignore = -1) {
        const Rect fp = footprintOf(c, size, facing);
        if (fp.x0 < inner_.x0 - 1e-9 || fp.y0 < inner_.y0 - 1e-9 || fp.x1 > inner_.x1 + 1e-9 ||
            fp.y1 > inner_.y1 + 1e-9)
            return -1;
        for (const Rect& k : keepOut_)
            if (fp.overlaps(k)) return -1;
        for (const auto& [r, idx] : placed_)
            if (idx != ignore && fp.overlaps(r, gap_)) return -1;
        std::vector<Rect> all;
        for (const auto& p : placed_) all.push_back(p.first);
        all.push_back(fp);
        if (!roomStaysOpen(s_, room_, all)) return -1;
        const CategoryInfo& info = cat_.category(category);
        Eigen::Vector3f color = info.color * static_cast<float>(rng_.uniform(0.85, 1.12));
        color = color.cwiseMin(1.f);
        SceneObject o = shapeObject(cat_.categoryIndex(category), size,
                                    {c.x(), c.y(), s_.floorZ(level_)}, facing, color);
        o.room = room_;
        o.level = level_;
        o.support = s_.rooms[static_cast<size_t>(room_)].floorObject;
        const int idx = s_.add(std::move(o));
        placed_.emplace_back(fp, idx);
        return idx;
    }

    /// Back against wall `side`, its centre at `t` along the wall (from the wall's low end).
    int onWall(const std::string& category, const Eigen::Vector3d& size, int side, double t) {
        const Eigen::Vector2d f = sideFacing(side);
        Eigen::Vector2d c;
        switch (side) {
            case 0:
                c = {inner_.x0 + t, inner_.y0 + size.y() / 2};
                break;
            case 1:
                c = {inner_.x0 + t, inner_.y1 - size.y() / 2};
                break;
            case 2:
                c = {inner_.x0 + size.y() / 2, inner_.y0 + t};
                break;
            default:
                c = {inner_.x1 - size.y() / 2, inner_.y0 + t};
                break;
        }
        return at(category, size, c, f);
    }

    /// Tries random positions along the given walls (all four when empty).
    int alongWalls(const std::string& category, const Eigen::Vector3d& size,
                   std::vector<int> sides = {}, int tries = 24) {
        if (sides.empty()) sides = {0, 1, 2, 3};
        for (int i = 0; i < tries; ++i) {
            const int side =
                sides[static_cast<size_t>(rng_.uniformInt(0, static_cast<int>(sides.size()) - 1))];
            const double len = wallLength(side);
            if (len < size.x()) continue;
            const double t = rng_.uniform(size.x() / 2, len - size.x() / 2);
            const int idx = onWall(category, size, side, t);
            if (idx >= 0) return idx;
        }
        return -1;
    }

    /// In the corner-most free spot of a wall: t at either end.
    int inCorner(const std::string& category, const Eigen::Vector3d& size, int side, bool low) {
        const double len = wallLength(side);
        if (len < size.x()) return -1;
        return onWall(category, size, side, low ? size.x() / 2 : len - size.x() / 2);
    }

    /// Beside an object (same facing, backs aligned), on its left (-1) or right (+1).
    int beside(int anchor, const std::string& category, const Eigen::Vector3d& size, int dir,
               double gap = 0.05) {
        const SceneObject& a = s_.objects[static_cast<size_t>(anchor)];
        const Eigen::Vector2d f = a.facing, u(f.y(), -f.x());
        const Eigen::Vector2d ac = centerOf(anchor);
        const Eigen::Vector2d c = ac + u * (dir * (a.size.x() / 2 + gap + size.x() / 2)) +
                                  f * (-a.size.y() / 2 + size.y() / 2);
        return at(category, size, c, f);
    }

    /// In front of an object, `gap` metres away, facing the same way (or back at it).
    int inFront(int anchor, const std::string& category, const Eigen::Vector3d& size, double gap,
                bool faceBack = false, int ignore = -1) {
        const SceneObject& a = s_.objects[static_cast<size_t>(anchor)];
        const Eigen::Vector2d f = a.facing;
        const Eigen::Vector2d c = centerOf(anchor) + f * (a.size.y() / 2 + gap + size.y() / 2);
        return at(category, size, c, faceBack ? Eigen::Vector2d(-f) : f, ignore);
    }

    int sideOf(int object) const {
        const Eigen::Vector2d f = s_.objects[static_cast<size_t>(object)].facing;
        if (f.y() > 0.5) return 0;
        if (f.y() < -0.5) return 1;
        return f.x() > 0.5 ? 2 : 3;
    }
    static int opposite(int side) { return side ^ 1; }
    Eigen::Vector2d centerOf(int object) const {
        return s_.objects[static_cast<size_t>(object)].footprint().center();
    }
    /// Along-wall coordinate of a point for wall `side`.
    double along(int side, const Eigen::Vector2d& p) const {
        return side < 2 ? p.x() - inner_.x0 : p.y() - inner_.y0;
    }
    /// Walls sorted longest first.
    std::vector<int> wallsByLength() {
        std::vector<int> sides = {0, 1, 2, 3};
        rng_.shuffle(sides);
        std::stable_sort(sides.begin(), sides.end(),
                         [&](int a, int b) { return wallLength(a) > wallLength(b) + 0.3; });
        return sides;
    }
    Rng& rng() { return rng_; }
    /// Clearance demanded between footprints (negative: pieces may touch).
    void setGap(double g) { gap_ = g; }
    size_t mark() const { return s_.objects.size(); }
    /// Removes every object added since `mark`.
    void rollback(size_t mark) {
        s_.objects.resize(mark);
        placed_.erase(
            std::remove_if(placed_.begin(), placed_.end(),
                           [&](const auto& p) { return p.second >= static_cast<int>(mark); }),
            placed_.end());
    }

  private:
    Scene& s_;
    int room_;
    Rng& rng_;
    const Catalogue& cat_;
    Rect inner_;
    int level_ = 0;
    std::vector<Rect> keepOut_;
    std::vector<std::pair<Rect, int>> placed_;
    double gap_ = 0.02;
};

void kitchen(Furnisher& f) {
    Rng& rng = f.rng();
    const auto walls = f.wallsByLength();
    bool done = false;
    for (int side : walls) {
        if (done) break;
        const double len = f.wallLength(side);
        if (len < 2.0) continue;
        for (int attempt = 0; attempt < 6 && !done; ++attempt) {
            // Counter run: [counter][stove][counter] with the fridge at one end.
            const double runLen = std::min(len - 0.1, rng.uniform(2.2, 4.2));
            const double fridgeW = rng.uniform(0.7, 0.85);
            const bool fridgeLow = rng.chance(0.5);
            const double start = rng.uniform(0.0, std::max(0.0, len - runLen));
            const double counterLen = runLen - fridgeW;
            if (counterLen < 1.4) continue;
            const double stoveAt = rng.uniform(0.45, counterLen - 0.9);
            const double depth = rng.uniform(0.58, 0.65), height = rng.uniform(0.88, 0.93);
            const double c0 = fridgeLow ? start + fridgeW : start;
            const size_t mark = f.mark();
            std::vector<int> made;
            auto place = [&](const std::string& cat, double t0, double w, double h) {
                if (w < 0.15) return true;
                const int idx = f.onWall(cat, {w, depth, h}, side, t0 + w / 2);
                if (idx < 0) return false;
                made.push_back(idx);
                return true;
            };
            const double fridgeT = fridgeLow ? start : start + counterLen;
            f.setGap(-1e-6);
            const bool ok =
                place("counter", c0, stoveAt, height) &&
                place("stove", c0 + stoveAt, 0.6, height) &&
                place("counter", c0 + stoveAt + 0.6, counterLen - stoveAt - 0.6, height) &&
                place("refrigerator", fridgeT, fridgeW, rng.uniform(1.7, 1.95));
            f.setGap(0.02);
            if (!ok) {
                f.rollback(mark);
                continue;
            }
            done = true;
        }
    }
    if (f.inner().width() > 3.6 && f.inner().depth() > 3.6 && rng.chance(0.4))
        f.at("counter", {1.6, 0.9, 0.9}, f.inner().center(), {0, 1});
    else if (rng.chance(0.35)) {
        const int t = f.alongWalls("table", f.sized("table", {0.6, 0.85, 1.0}));
        if (t >= 0)
            for (int dir : {-1, 1})
                if (rng.chance(0.8)) f.beside(t, "chair", f.sized("chair"), dir, 0.02);
    }
}

void diningTable(Furnisher& f, double scale) {
    Rng& rng = f.rng();
    const Rect& r = f.inner();
    const bool alongX = r.width() >= r.depth();
    const double len =
        std::min(rng.uniform(1.4, 2.0) * scale, 0.5 * std::max(r.width(), r.depth()));
    const Eigen::Vector3d size(len, rng.uniform(0.85, 1.0), rng.uniform(0.73, 0.77));
    const Eigen::Vector2d facing = alongX ? Eigen::Vector2d(0, 1) : Eigen::Vector2d(1, 0);
    Eigen::Vector2d c =
        r.center() + Eigen::Vector2d(rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2));
    const int t = f.at("table", size, c, facing);
    if (t < 0) return;
    const Eigen::Vector2d u(facing.y(), -facing.x());
    const int perSide = std::max(1, static_cast<int>(len / 0.62));
    for (int side : {-1, 1})
        for (int i = 0; i < perSide; ++i) {
            if (!rng.chance(0.85)) continue;
            const double a = -len / 2 + (i + 0.5) * len / perSide;
            const Eigen::Vector3d cs = f.sized("chair");
            const Eigen::Vector2d pos =
                c + u * a + facing * (side * (size.y() / 2 + cs.y() / 2 - 0.12));
            f.at("chair", cs, pos, Eigen::Vector2d(-side * facing), t);
        }
}

void livingRoom(Furnisher& f) {
    Rng& rng = f.rng();
    int sofa = -1;
    for (int side : f.wallsByLength()) {
        if (f.wallLength(side) < 2.4) continue;
        sofa = f.alongWalls("sofa", f.sized("sofa"), {side}, 10);
        if (sofa >= 0) break;
    }
    if (sofa >= 0) {
        f.inFront(sofa, "coffee table", f.sized("coffee table"), rng.uniform(0.35, 0.5));
        const int side = f.sideOf(sofa);
        const int opp = Furnisher::opposite(side);
        const double t = f.along(opp, f.centerOf(sofa));
        const Eigen::Vector3d ts = f.sized("tv stand");
        if (f.onWall("tv stand", ts, opp, t) < 0 && rng.chance(0.9))
            f.alongWalls("tv stand", ts, {opp}, 10);
        if (rng.chance(0.7))
            f.beside(sofa, "side table", f.sized("side table"), rng.chance(0.5) ? -1 : 1);
    } else {
        f.alongWalls("tv stand", f.sized("tv stand"));
    }
    if (rng.chance(0.55)) f.alongWalls("armchair", f.sized("armchair"));
    if (rng.chance(0.6)) f.alongWalls("bookshelf", f.sized("bookshelf"));
    if (rng.chance(0.25)) f.alongWalls("bookshelf", f.sized("bookshelf"));
}

void bedroom(Furnisher& f) {
    Rng& rng = f.rng();
    const bool dbl = std::min(f.inner().width(), f.inner().depth()) > 3.1 && rng.chance(0.75);
    Eigen::Vector3d bs = f.sized("bed");
    if (!dbl) bs.x() = rng.uniform(0.9, 1.2);
    int bed = -1;
    for (int side : f.wallsByLength()) {
        bed = f.alongWalls("bed", bs, {side}, 10);
        if (bed >= 0) break;
    }
    if (bed >= 0)
        for (int dir : {-1, 1})
            if (rng.chance(0.8)) f.beside(bed, "nightstand", f.sized("nightstand"), dir);
    if (rng.chance(0.8))
        f.alongWalls("wardrobe", f.sized("wardrobe", {rng.uniform(0.8, 1.3), 1, 1}));
    if (rng.chance(0.45)) f.alongWalls("dresser", f.sized("dresser"));
    if (rng.chance(0.3)) {
        const int desk = f.alongWalls("desk", f.sized("desk"));
        if (desk >= 0) f.inFront(desk, "office chair", f.sized("office chair"), -0.15, true, desk);
    }
    if (rng.chance(0.12)) f.alongWalls("bookshelf", f.sized("bookshelf"));
}

void bathroom(Furnisher& f, bool full) {
    Rng& rng = f.rng();
    if (full) {
        bool tub = false;
        if (rng.chance(0.75))
            for (int side : f.wallsByLength()) {
                const Eigen::Vector3d ts = f.sized("bathtub");
                if (f.wallLength(side) < ts.x()) continue;
                if (f.inCorner("bathtub", ts, side, rng.chance(0.5)) >= 0 ||
                    f.alongWalls("bathtub", ts, {side}, 6) >= 0) {
                    tub = true;
                    break;
                }
            }
        if (!tub) f.inCorner("shower", f.sized("shower"), rng.uniformInt(0, 3), rng.chance(0.5));
    }
    f.alongWalls("toilet", f.sized("toilet"));
    f.alongWalls("vanity", f.sized("vanity", {full ? 1.0 : 0.7, full ? 1.0 : 0.85, 1.0}));
}

void office(Furnisher& f) {
    Rng& rng = f.rng();
    const int desk = f.alongWalls("desk", f.sized("desk"));
    if (desk >= 0) f.inFront(desk, "office chair", f.sized("office chair"), -0.15, true, desk);
    f.alongWalls("bookshelf", f.sized("bookshelf"));
    if (rng.chance(0.5)) f.alongWalls("bookshelf", f.sized("bookshelf"));
    if (rng.chance(0.3)) f.alongWalls("cabinet", f.sized("cabinet"));
    if (rng.chance(0.2)) f.alongWalls("armchair", f.sized("armchair"));
}

void furnishRoom(Scene& s, int room, Rng& rng) {
    Furnisher f(s, room, rng);
    const std::string& code = s.rooms[static_cast<size_t>(room)].code;
    if (code == "k") {
        kitchen(f);
    } else if (code == "d") {
        diningTable(f, 1.0);
        if (rng.chance(0.6)) f.alongWalls("cabinet", f.sized("cabinet"));
    } else if (code == "l" || code == "f") {
        livingRoom(f);
    } else if (code == "b") {
        bedroom(f);
    } else if (code == "a") {
        bathroom(f, true);
    } else if (code == "t") {
        bathroom(f, false);
    } else if (code == "o") {
        office(f);
    } else if (code == "h") {
        if (rng.chance(0.4)) f.alongWalls("console table", f.sized("console table"));
    } else if (code == "e") {
        if (rng.chance(0.8)) f.alongWalls("shoe rack", f.sized("shoe rack"));
        if (rng.chance(0.5)) f.alongWalls("bench", f.sized("bench"));
        if (rng.chance(0.3)) f.alongWalls("cabinet", f.sized("cabinet", {0.8, 1, 1}));
    } else if (code == "c") {
        f.alongWalls("shelf", f.sized("shelf", {rng.uniform(0.7, 1.1), 1, 1}));
        if (rng.chance(0.5)) f.alongWalls("shelf", f.sized("shelf", {0.8, 1, 1}));
    } else if (code == "j") {
        const int wm = f.alongWalls("washing machine", f.sized("washing machine"));
        if (wm >= 0 && f.beside(wm, "dryer", f.sized("dryer"), 1, 0.03) < 0)
            f.beside(wm, "dryer", f.sized("dryer"), -1, 0.03);
        if (rng.chance(0.6)) f.alongWalls("shelf", f.sized("shelf"));
    } else if (code == "g") {
        if (rng.chance(0.7)) {
            const Rect& r = f.inner();
            const bool alongX = r.width() >= r.depth();
            f.at("car", f.sized("car"), r.center(),
                 alongX ? Eigen::Vector2d(1, 0) : Eigen::Vector2d(0, 1));
        }
        f.alongWalls("workbench", f.sized("workbench"));
        f.alongWalls("shelf", f.sized("shelf"));
    } else if (code == "u") {
        f.alongWalls("shelf", f.sized("shelf"));
        if (rng.chance(0.4)) f.alongWalls("shelf", f.sized("shelf"));
    }
}

}  // namespace

std::vector<Rect> doorZones(const Scene& s, int room, double depth) {
    std::vector<Rect> out;
    const Rect& r = s.rooms[static_cast<size_t>(room)].rect;
    for (const Door& d : s.doors) {
        if (d.roomA != room && d.roomB != room) continue;
        const double lo = d.lo - 0.1, hi = d.hi + 0.1;
        if (d.alongY) {
            const bool west = std::abs(d.coord - r.x0) < 1e-6;
            out.push_back(west ? Rect{d.coord, lo, d.coord + depth, hi}
                               : Rect{d.coord - depth, lo, d.coord, hi});
        } else {
            const bool south = std::abs(d.coord - r.y0) < 1e-6;
            out.push_back(south ? Rect{lo, d.coord, hi, d.coord + depth}
                                : Rect{lo, d.coord - depth, hi, d.coord});
        }
    }
    return out;
}

bool roomStaysOpen(const Scene& s, int room, const std::vector<Rect>& footprints,
                   double minFreeShare) {
    const Rect& r = s.rooms[static_cast<size_t>(room)].rect;
    const double cell = 0.1;
    const int nx = std::max(1, static_cast<int>(std::ceil(r.width() / cell)));
    const int ny = std::max(1, static_cast<int>(std::ceil(r.depth() / cell)));
    std::vector<char> blocked(static_cast<size_t>(nx * ny), 0);
    const double m = kSkin + kRobot;
    int open = 0;
    auto centre = [&](int i, int j) {
        return Eigen::Vector2d(r.x0 + (i + 0.5) * cell, r.y0 + (j + 0.5) * cell);
    };
    std::vector<Rect> grown;
    for (const Rect& f : footprints) grown.push_back(f.grown(kRobot));
    for (const Rect& h : s.holes[static_cast<size_t>(s.rooms[static_cast<size_t>(room)].level)])
        grown.push_back(h.grown(kRobot));
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
            const Eigen::Vector2d p = centre(i, j);
            bool b = !r.contains(p, m);
            for (size_t k = 0; !b && k < grown.size(); ++k) b = grown[k].contains(p);
            blocked[static_cast<size_t>(j * nx + i)] = b;
            open += !b;
        }
    // Seeds: the free cells just inside each door.
    std::vector<int> seeds;
    for (const Rect& z : doorZones(s, room, m + 0.1)) {
        int best = -1;
        double bestD = 1e9;
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i) {
                const Eigen::Vector2d p = centre(i, j);
                if (blocked[static_cast<size_t>(j * nx + i)] || !z.grown(0.15).contains(p))
                    continue;
                const double d = (p - z.center()).norm();
                if (d < bestD) {
                    bestD = d;
                    best = j * nx + i;
                }
            }
        if (best < 0) return false;
        seeds.push_back(best);
    }
    if (open == 0) return false;
    if (seeds.empty()) {
        for (int k = 0; k < nx * ny; ++k)
            if (!blocked[static_cast<size_t>(k)]) {
                seeds.push_back(k);
                break;
            }
    }
    std::vector<char> seen(blocked.size(), 0);
    std::deque<int> q{seeds.front()};
    seen[static_cast<size_t>(seeds.front())] = 1;
    int reached = 0;
    while (!q.empty()) {
        const int k = q.front();
        q.pop_front();
        ++reached;
        const int i = k % nx, j = k / nx;
        const int nb[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
        for (const auto& d : nb) {
            const int a = i + d[0], b = j + d[1];
            if (a < 0 || b < 0 || a >= nx || b >= ny) continue;
            const int n = b * nx + a;
            if (blocked[static_cast<size_t>(n)] || seen[static_cast<size_t>(n)]) continue;
            seen[static_cast<size_t>(n)] = 1;
            q.push_back(n);
        }
    }
    for (int sIdx : seeds)
        if (!seen[static_cast<size_t>(sIdx)]) return false;
    int total = nx * ny;
    (void)total;
    return reached >= minFreeShare * open;
}

void furnishRooms(Scene& s, Rng& rng) {
    for (int r = 0; r < static_cast<int>(s.rooms.size()); ++r) {
        Rng roomRng = rng.fork(static_cast<uint64_t>(r) + 1);
        furnishRoom(s, r, roomRng);
    }
}

}  // namespace proreff
