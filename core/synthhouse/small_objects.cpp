#include "core/synthhouse/small_objects.h"

#include <algorithm>
#include <cmath>

#include "core/features/look_alikes.h"
#include "core/synthhouse/catalogue.h"
#include "core/synthhouse/furnishing.h"
#include "core/synthhouse/object_shapes.h"

namespace proreff {

namespace {

constexpr double kLookAlikeChance = 0.3;

bool contains(const std::vector<std::string>& v, const std::string& s) {
    return std::find(v.begin(), v.end(), s) != v.end();
}

class Placer {
  public:
    Placer(Scene& s, Rng& rng) : s_(s), rng_(rng), cat_(synthCatalogue()) {}

    Eigen::Vector3d sizeOf(const std::string& category, const Eigen::Vector3d& scale) {
        const CategoryInfo& c = cat_.category(category);
        Eigen::Vector3d sz = c.size.cwiseProduct(scale);
        const double k = 1.0 + rng_.uniform(-c.sizeJitter, c.sizeJitter);
        for (int i = 0; i < 3; ++i) sz[i] *= k;
        return sz;
    }

    /// Puts one object on a surface of `support`; false when nothing fits.
    bool onSupport(const std::string& category, int support, const ObjectRule* rule, int anchor) {
        SceneObject& sup = s_.objects[static_cast<size_t>(support)];
        if (sup.surfaces.empty()) return false;
        const Eigen::Vector3d scale = rule ? rule->scale : Eigen::Vector3d(1, 1, 1);
        const std::string zone = rule ? rule->zone : std::string();
        for (int attempt = 0; attempt < 40; ++attempt) {
            const size_t si =
                static_cast<size_t>(rng_.uniformInt(0, static_cast<int>(sup.surfaces.size()) - 1));
            Surface& surf = sup.surfaces[si];
            Eigen::Vector3d size = sizeOf(category, scale);
            if (category == "book" && surf.clearance < 1e8)  // upright on a shelf
                size = {rng_.uniform(0.03, 0.05), rng_.uniform(0.15, 0.2), rng_.uniform(0.2, 0.25)};
            if (size.z() > surf.clearance) continue;
            Eigen::Vector2d facing = surf.facing;
            if (rng_.chance(0.3) && cat_.category(category).shape == Shape::Box &&
                category != "tv" && category != "monitor")
                facing = Eigen::Vector2d(facing.y(), -facing.x());
            const Rect probe = footprintOf({0, 0}, size, facing);
            const Rect& r = surf.rect;
            if (probe.width() > r.width() || probe.depth() > r.depth()) continue;
            const Eigen::Vector2d p(rng_.uniform(r.x0 - probe.x0, r.x1 - probe.x1),
                                    rng_.uniform(r.y0 - probe.y0, r.y1 - probe.y1));
            if (!inZone(surf, p, zone)) continue;
            if (!nearAnchor(p, rule, anchor)) continue;
            const Rect fp = footprintOf(p, size, facing);
            bool clash = false;
            for (const Rect& u : surf.used) clash = clash || fp.overlaps(u, 0.02);
            if (clash) continue;
            surf.used.push_back(fp);
            const double z = surf.z;
            add(category, size, {p.x(), p.y(), z}, facing, support, sup.room, sup.level);
            return true;
        }
        return false;
    }

    /// Puts one object on the free floor of a room; false when nothing fits.
    bool onFloor(const std::string& category, int room, const ObjectRule* rule, int anchor) {
        const SceneRoom& rm = s_.rooms[static_cast<size_t>(room)];
        const Rect inner = rm.rect.grown(-0.07);
        const Eigen::Vector3d scale = rule ? rule->scale : Eigen::Vector3d(1, 1, 1);
        std::vector<Rect> standing;
        for (const SceneObject& o : s_.objects)
            if (o.room == room && o.support == rm.floorObject) standing.push_back(o.footprint());
        const auto zones = doorZones(s_, room);
        for (int attempt = 0; attempt < 40; ++attempt) {
            const Eigen::Vector3d size = sizeOf(category, scale);
            const int side = rng_.uniformInt(0, 3);
            const Eigen::Vector2d facing = side == 0   ? Eigen::Vector2d(0, 1)
                                           : side == 1 ? Eigen::Vector2d(0, -1)
                                           : side == 2 ? Eigen::Vector2d(1, 0)
                                                       : Eigen::Vector2d(-1, 0);
            const Rect probe = footprintOf({0, 0}, size, facing);
            if (probe.width() > inner.width() || probe.depth() > inner.depth()) return false;
            Eigen::Vector2d p(rng_.uniform(inner.x0 - probe.x0, inner.x1 - probe.x1),
                              rng_.uniform(inner.y0 - probe.y0, inner.y1 - probe.y1));
            if (rule && !rule->anchor.empty()) {
                if (!nearAnchor(p, rule, anchor)) continue;
            } else {
                // Against a wall: snap the back to the wall of `side`.
                switch (side) {
                    case 0:
                        p.y() = inner.y0 - probe.y0;
                        break;
                    case 1:
                        p.y() = inner.y1 - probe.y1;
                        break;
                    case 2:
                        p.x() = inner.x0 - probe.x0;
                        break;
                    default:
                        p.x() = inner.x1 - probe.x1;
                        break;
                }
            }
            const Rect fp = footprintOf(p, size, facing);
            bool clash = false;
            for (const Rect& u : standing) clash = clash || fp.overlaps(u, 0.05);
            for (const Rect& z : zones) clash = clash || fp.overlaps(z);
            for (const Rect& h : s_.holes[static_cast<size_t>(rm.level)])
                clash = clash || fp.overlaps(h, 0.1);
            if (clash) continue;
            standing.push_back(fp);
            if (!roomStaysOpen(s_, room, standing)) {
                standing.pop_back();
                continue;
            }
            add(category, size, {p.x(), p.y(), s_.floorZ(rm.level)}, facing, rm.floorObject, room,
                rm.level);
            return true;
        }
        return false;
    }

  private:
    bool inZone(const Surface& s, const Eigen::Vector2d& p, const std::string& zone) const {
        if (zone.empty()) return true;
        const Eigen::Vector2d c = s.rect.center();
        const double depth = std::abs(s.facing.x()) > 0.5 ? s.rect.width() : s.rect.depth();
        const double w = std::abs(s.facing.x()) > 0.5 ? s.rect.depth() : s.rect.width();
        const double along = (p - c).dot(s.facing) / (0.5 * depth);  // -1 back .. +1 front
        const Eigen::Vector2d u(s.facing.y(), -s.facing.x());
        const double across = (p - c).dot(u) / (0.5 * w);
        if (zone == "back") return along < -0.2;
        if (zone == "front") return along > 0.0;
        if (zone == "centre") return std::abs(along) < 0.4 && std::abs(across) < 0.4;
        return true;
    }
    bool nearAnchor(const Eigen::Vector2d& p, const ObjectRule* rule, int anchor) const {
        if (!rule || rule->anchor.empty() || anchor < 0) return true;
        const double d = (p - s_.objects[static_cast<size_t>(anchor)].footprint().center()).norm();
        return d >= rule->nearMin && d <= rule->nearMax;
    }
    void add(const std::string& category, const Eigen::Vector3d& size, const Eigen::Vector3d& base,
             const Eigen::Vector2d& facing, int support, int room, int level) {
        const CategoryInfo& info = cat_.category(category);
        Eigen::Vector3f color = info.color * static_cast<float>(rng_.uniform(0.8, 1.15));
        for (int i = 0; i < 3; ++i)
            color[i] =
                std::clamp(color[i] + static_cast<float>(rng_.uniform(-0.05, 0.05)), 0.f, 1.f);
        SceneObject o = shapeObject(cat_.categoryIndex(category), size, base, facing, color);
        o.support = support;
        o.room = room;
        o.level = level;
        s_.add(std::move(o));
    }

    Scene& s_;
    Rng& rng_;
    const Catalogue& cat_;
};

std::vector<int> objectsIn(const Scene& s, int room, const std::string& category) {
    std::vector<int> out;
    const int c = synthCatalogue().categoryIndex(category);
    for (size_t i = 0; i < s.objects.size(); ++i)
        if (s.objects[i].room == room && s.objects[i].category == c)
            out.push_back(static_cast<int>(i));
    return out;
}

/// With some chance a drinkware look-alike of `category` (its family in the encoders' table,
/// core/features/look_alikes.h: cup / mug / bowl / vase) joins it on the same support. Other
/// families are placed by their own rules only.
void addLookAlike(Placer& placer, const std::string& category, int support, Rng& rng) {
    const Catalogue& cat = synthCatalogue();
    const std::string& familyName = lookAlikeFamilyOf(category);
    if (familyName != "drinkware") return;
    const auto& families = lookAlikeFamilies();
    const auto family =
        std::find_if(families.begin(), families.end(),
                     [&](const LookAlikeFamily& f) { return f.name == familyName; });
    if (!rng.chance(kLookAlikeChance)) return;
    std::vector<std::string> others;
    for (const auto& name : family->members) {
        const CategoryInfo* c = cat.findCategory(name);
        if (c && name != category && c->homeRooms.empty() && c->size.maxCoeff() < 0.8)
            others.push_back(name);
    }
    if (others.empty()) return;
    placer.onSupport(
        others[static_cast<size_t>(rng.uniformInt(0, static_cast<int>(others.size()) - 1))],
        support, nullptr, -1);
}

void applyRule(Scene& s, Placer& placer, const ObjectRule& rule, int room, Rng& rng) {
    int anchor = -1;
    if (!rule.anchor.empty()) {
        const auto anchors = objectsIn(s, room, rule.anchor);
        if (anchors.empty()) return;
        anchor =
            anchors[static_cast<size_t>(rng.uniformInt(0, static_cast<int>(anchors.size()) - 1))];
    }
    for (const std::string& sup : rule.supports) {
        if (sup == "floor") {
            if (!rng.chance(rule.probability)) continue;
            const int n = rng.uniformInt(rule.minCount, rule.maxCount);
            for (int i = 0; i < n; ++i) placer.onFloor(rule.category, room, &rule, anchor);
            continue;
        }
        for (int support : objectsIn(s, room, sup)) {
            if (!rng.chance(rule.probability)) continue;
            const int n = rng.uniformInt(rule.minCount, rule.maxCount);
            for (int i = 0; i < n; ++i)
                if (placer.onSupport(rule.category, support, &rule, anchor))
                    addLookAlike(placer, rule.category, support, rng);
        }
    }
}

void placeUnusual(Scene& s, Placer& placer, Rng& rng) {
    const Catalogue& cat = synthCatalogue();
    for (int level = 0; level < s.levels; ++level) {
        std::vector<int> rooms;
        for (size_t r = 0; r < s.rooms.size(); ++r)
            if (s.rooms[r].level == level && s.rooms[r].code != "s")
                rooms.push_back(static_cast<int>(r));
        if (rooms.empty()) continue;
        for (const CategoryInfo& c : cat.categories) {
            if (!c.target || !c.homeRooms.empty() || c.size.maxCoeff() > 0.8) continue;
            if (!rng.chance(cat.unusualChance)) continue;
            const int room =
                rooms[static_cast<size_t>(rng.uniformInt(0, static_cast<int>(rooms.size()) - 1))];
            std::vector<int> supports;
            for (size_t i = 0; i < s.objects.size(); ++i) {
                const SceneObject& o = s.objects[i];
                if (o.room == room && !o.surfaces.empty() &&
                    !cat.categories[static_cast<size_t>(o.category)].structural &&
                    cat.categories[static_cast<size_t>(o.category)].homeRooms.size() > 0)
                    supports.push_back(static_cast<int>(i));
            }
            if (!supports.empty() && (rng.chance(0.8) || c.name == "cup"))
                placer.onSupport(c.name,
                                 supports[static_cast<size_t>(
                                     rng.uniformInt(0, static_cast<int>(supports.size()) - 1))],
                                 nullptr, -1);
            else
                placer.onFloor(c.name, room, nullptr, -1);
        }
    }
}

}  // namespace

void placeSmallObjects(Scene& s, Rng& rng) {
    Placer placer(s, rng);
    const Catalogue& cat = synthCatalogue();
    const size_t rooms = s.rooms.size();
    for (size_t r = 0; r < rooms; ++r) {
        const std::string& code = s.rooms[r].code;
        for (const ObjectRule& rule : cat.rules)
            if (contains(rule.rooms, code) || contains(rule.rooms, "*"))
                applyRule(s, placer, rule, static_cast<int>(r), rng);
    }
    placeUnusual(s, placer, rng);
}

}  // namespace proreff
