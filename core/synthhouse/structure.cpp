#include "core/synthhouse/structure.h"

#include <algorithm>
#include <cmath>

#include "core/synthhouse/catalogue.h"

namespace proreff {

namespace {

constexpr double kSkin = 0.05;
constexpr double kEps = 1e-6;

Eigen::AlignedBox3d box(double x0, double y0, double z0, double x1, double y1, double z1) {
    return Eigen::AlignedBox3d(Eigen::Vector3d(x0, y0, z0), Eigen::Vector3d(x1, y1, z1));
}

Eigen::Vector3f jitter(const Eigen::Vector3f& c, Rng& rng, double amount) {
    const float k = static_cast<float>(1.0 + rng.uniform(-amount, amount));
    Eigen::Vector3f out = c * k;
    for (int i = 0; i < 3; ++i)
        out[i] = std::clamp(out[i] + static_cast<float>(rng.uniform(-0.03, 0.03)), 0.f, 1.f);
    return out;
}

SceneObject object(const std::string& category, int room, int level) {
    SceneObject o;
    o.category = synthCatalogue().categoryIndex(category);
    o.room = room;
    o.level = level;
    return o;
}

void addWalls(Scene& s, int r, Rng& rng) {
    const SceneRoom& room = s.rooms[static_cast<size_t>(r)];
    const double zf = s.floorZ(room.level), zc = zf + s.ceiling;
    const Rect& q = room.rect;
    const Eigen::Vector3f color = jitter(synthCatalogue().room(room.code).wallColor, rng, 0.08);
    SceneObject o = object("wall", r, room.level);
    // side: 0 south (y0), 1 north (y1), 2 west (x0), 3 east (x1)
    for (int side = 0; side < 4; ++side) {
        const bool alongY = side >= 2;
        const double line = side == 0 ? q.y0 : side == 1 ? q.y1 : side == 2 ? q.x0 : q.x1;
        const double lo = alongY ? q.y0 : q.x0, hi = alongY ? q.y1 : q.x1;
        const bool exterior = line < kEps || (alongY ? std::abs(line - s.width) < kEps
                                                     : std::abs(line - s.depth) < kEps);
        const bool lowSide = side == 0 || side == 2;  // the room lies on the + side of the line
        double in0 = lowSide ? line : line - kSkin, in1 = lowSide ? line + kSkin : line;
        if (exterior) (lowSide ? in0 : in1) += lowSide ? -0.05 : 0.05;
        std::vector<std::pair<double, double>> cuts;
        std::vector<double> tops;
        for (const Door& d : s.doors) {
            if (d.level != room.level || d.alongY != alongY || std::abs(d.coord - line) > kEps)
                continue;
            if (d.roomA != r && d.roomB != r) continue;
            cuts.emplace_back(d.lo, d.hi);
            tops.push_back(d.top);
        }
        std::vector<size_t> order(cuts.size());
        for (size_t i = 0; i < order.size(); ++i) order[i] = i;
        std::sort(order.begin(), order.end(),
                  [&](size_t a, size_t b) { return cuts[a].first < cuts[b].first; });
        auto piece = [&](double a, double b, double z0, double z1) {
            if (b - a < 1e-4 || z1 - z0 < 1e-4) return;
            Part p;
            p.box = alongY ? box(in0, a, z0, in1, b, z1) : box(a, in0, z0, b, in1, z1);
            p.color = color;
            o.parts.push_back(p);
        };
        double cursor = lo;
        for (size_t i : order) {
            piece(cursor, cuts[i].first, zf, zc);
            piece(cuts[i].first, cuts[i].second, zf + tops[i], zc);
            cursor = cuts[i].second;
        }
        piece(cursor, hi, zf, zc);
    }
    s.add(std::move(o));
}

void addSlabs(Scene& s, int r, Rng& rng) {
    SceneRoom& room = s.rooms[static_cast<size_t>(r)];
    const double zf = s.floorZ(room.level);
    const auto& cat = synthCatalogue();
    auto cut = [&](std::vector<Rect> rects, const std::vector<Rect>& holes) {
        for (const Rect& h : holes) {
            std::vector<Rect> next;
            for (const Rect& q : rects)
                for (const Rect& part : subtractRect(q, h)) next.push_back(part);
            rects = std::move(next);
        }
        return rects;
    };
    SceneObject floor = object("floor", r, room.level);
    const Eigen::Vector3f fc = jitter(cat.room(room.code).floorColor, rng, 0.1);
    for (const Rect& q : cut({room.rect}, s.holes[static_cast<size_t>(room.level)])) {
        Part p;
        p.box = box(q.x0, q.y0, zf - 0.1, q.x1, q.y1, zf);
        p.color = fc;
        floor.parts.push_back(p);
    }
    room.floorObject = s.add(std::move(floor));

    SceneObject ceiling = object("ceiling", r, room.level);
    const Eigen::Vector3f cc = jitter(cat.category("ceiling").color, rng, 0.04);
    const std::vector<Rect> above = room.level + 1 < s.levels
                                        ? s.holes[static_cast<size_t>(room.level + 1)]
                                        : std::vector<Rect>{};
    for (const Rect& q : cut({room.rect}, above)) {
        Part p;
        p.box = box(q.x0, q.y0, zf + s.ceiling, q.x1, q.y1, zf + s.ceiling + 0.05);
        p.color = cc;
        ceiling.parts.push_back(p);
    }
    s.add(std::move(ceiling));
}

void addDoorFrame(Scene& s, const Door& d, Rng& rng) {
    if (!d.frame) return;
    const double zf = s.floorZ(d.level);
    SceneObject o = object("door", d.roomA, d.level);
    const Eigen::Vector3f c = jitter(synthCatalogue().category("door").color, rng, 0.1);
    auto part = [&](double a0, double a1, double z0, double z1) {
        Part p;
        p.box = d.alongY ? box(d.coord - 0.06, a0, z0, d.coord + 0.06, a1, z1)
                         : box(a0, d.coord - 0.06, z0, a1, d.coord + 0.06, z1);
        p.color = c;
        o.parts.push_back(p);
    };
    part(d.lo, d.lo + 0.04, zf, zf + d.top);
    part(d.hi - 0.04, d.hi, zf, zf + d.top);
    part(d.lo, d.hi, zf + d.top - 0.04, zf + d.top);
    s.add(std::move(o));
}

void addFlight(Scene& s, const StairFlight& f, Rng& rng) {
    const auto& cat = synthCatalogue();
    const double z0 = s.floorZ(f.fromLevel);
    const int steps = f.rises - 1;
    const double tread = f.lane.width() / steps;
    SceneObject o = object("stairs", f.room, f.fromLevel);
    o.facing = {f.upPositiveX ? -1.0 : 1.0, 0.0};
    const Eigen::Vector3f c = jitter(cat.category("stairs").color, rng, 0.1);
    for (int i = 1; i <= steps; ++i) {
        const double a = f.upPositiveX ? f.lane.x0 + (i - 1) * tread : f.lane.x1 - i * tread;
        Part p;
        p.box = box(a, f.lane.y0, z0, a + tread, f.lane.y1, z0 + i * f.rise);
        p.color = c;
        o.parts.push_back(p);
    }
    s.add(std::move(o));

    // Railings around the opening on the floor above (the arrival end stays open).
    const int upper = f.fromLevel + 1;
    const int room = stairRoomOn(s, upper);
    const double zu = s.floorZ(upper);
    SceneObject r = object("railing", room, upper);
    const Eigen::Vector3f rc = jitter(cat.category("railing").color, rng, 0.1);
    const Rect& h = f.lane;
    auto rail = [&](double x0, double y0, double x1, double y1) {
        Part p;
        p.box = box(x0, y0, zu, x1, y1, zu + 0.95);
        p.color = rc;
        r.parts.push_back(p);
    };
    if (f.upPositiveX)
        rail(h.x0, h.y0, h.x0 + 0.05, h.y1);
    else
        rail(h.x1 - 0.05, h.y0, h.x1, h.y1);
    const Rect& sr = s.rooms[static_cast<size_t>(room)].rect;
    // Sides of the lane that do not lie on the stairwell's walls.
    if (h.y0 > sr.y0 + kEps) rail(h.x0, h.y0, h.x1, h.y0 + 0.05);
    if (h.y1 < sr.y1 - kEps) rail(h.x0, h.y1 - 0.05, h.x1, h.y1);
    s.add(std::move(r));
}

}  // namespace

int stairRoomOn(const Scene& s, int level) {
    for (size_t i = 0; i < s.rooms.size(); ++i)
        if (s.rooms[i].level == level && s.rooms[i].code == "s") return static_cast<int>(i);
    return -1;
}

void buildStructure(Scene& s, Rng& rng) {
    for (int r = 0; r < static_cast<int>(s.rooms.size()); ++r) {
        addSlabs(s, r, rng);
        addWalls(s, r, rng);
    }
    for (const Door& d : s.doors) addDoorFrame(s, d, rng);
    for (const StairFlight& f : s.flights) addFlight(s, f, rng);
}

}  // namespace proreff
