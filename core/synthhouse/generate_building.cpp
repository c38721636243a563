#include "core/synthhouse/generate_building.h"

#include <cmath>
#include <cstdio>

#include "core/synthhouse/catalogue.h"
#include "core/synthhouse/floor_plan.h"
#include "core/synthhouse/furnishing.h"
#include "core/synthhouse/mesh_builder.h"
#include "core/synthhouse/small_objects.h"
#include "core/synthhouse/structure.h"
#include "core/synthhouse/view_graph.h"
#include "core/synthhouse/visibility.h"

namespace proreff {

namespace {

std::string hexId(uint64_t seed, size_t index) {
    const uint64_t a = mix64(seed ^ mix64(0xA5A5ull + index));
    const uint64_t b = mix64(a ^ 0x1234567ull);
    char buf[33];
    std::snprintf(buf, sizeof buf, "%016llx%016llx", static_cast<unsigned long long>(a),
                  static_cast<unsigned long long>(b));
    return buf;
}

House buildHouse(const Scene& s, const std::string& scan) {
    const Catalogue& cat = synthCatalogue();
    House h;
    h.name = scan;
    h.label = "synthhouse";
    h.boxMin = {0, 0, -0.1};
    h.boxMax = {s.width, s.depth, s.floorZ(s.levels - 1) + s.ceiling + 0.05};
    for (int l = 0; l < s.levels; ++l) {
        HouseLevel lv;
        lv.index = l;
        lv.label = std::to_string(l);
        lv.position = {s.width / 2, s.depth / 2, s.floorZ(l)};
        lv.boxMin = {0, 0, s.floorZ(l)};
        lv.boxMax = {s.width, s.depth, s.floorZ(l) + s.ceiling};
        h.levels.push_back(lv);
    }
    for (size_t r = 0; r < s.rooms.size(); ++r) {
        const SceneRoom& room = s.rooms[r];
        HouseRegion g;
        g.index = static_cast<int>(r);
        g.level = room.level;
        g.label = room.code;
        const double z = s.floorZ(room.level);
        g.position = {room.rect.center().x(), room.rect.center().y(), z};
        g.boxMin = {room.rect.x0, room.rect.y0, z};
        g.boxMax = {room.rect.x1, room.rect.y1, z + s.ceiling};
        g.height = s.ceiling;
        h.regions.push_back(g);
    }
    for (size_t c = 0; c < cat.categories.size(); ++c) {
        HouseCategory hc;
        hc.index = static_cast<int>(c);
        hc.mappingIndex = static_cast<int>(c) + 1;
        hc.name = cat.categories[c].name;
        hc.mpcat40Index = cat.categories[c].mpcat40Index;
        hc.mpcat40Name = cat.categories[c].mpcat40Name;
        h.categories.push_back(hc);
    }
    for (size_t i = 0; i < s.objects.size(); ++i) {
        const SceneObject& o = s.objects[i];
        const auto b = o.bounds();
        HouseObject ho;
        ho.index = static_cast<int>(i);
        ho.region = o.room;
        ho.category = o.category;
        ho.center = b.center();
        const Eigen::Vector3d half = 0.5 * (b.max() - b.min());
        // axis0 runs across the object's facing, axis1 along it (axis0 x axis1 = +z).
        ho.axis0 = Eigen::Vector3d(o.facing.y(), -o.facing.x(), 0);
        ho.axis1 = Eigen::Vector3d(o.facing.x(), o.facing.y(), 0);
        const bool facesX = std::abs(o.facing.x()) > 0.5;
        ho.radii = facesX ? Eigen::Vector3d(half.y(), half.x(), half.z()) : half;
        h.objects.push_back(ho);
    }
    return h;
}

}  // namespace

std::string synthScanName(uint64_t seed) {
    static const char* alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789";
    uint64_t x = mix64(seed ^ 0x5CA7ull);
    std::string out;
    for (int i = 0; i < 11; ++i) {
        if (i == 6) x = mix64(x);
        out.push_back(alphabet[x % 62]);
        x /= 62;
    }
    return out;
}

SynthBuilding generateBuilding(const BuildingSpec& spec, uint64_t seed) {
    spec.validate();
    Rng rng(seed);
    Rng layoutRng = rng.fork(1), structRng = rng.fork(2), furnRng = rng.fork(3),
        smallRng = rng.fork(4), graphRng = rng.fork(5);
    Scene scene = layoutBuilding(spec, layoutRng);
    buildStructure(scene, structRng);
    furnishRooms(scene, furnRng);
    placeSmallObjects(scene, smallRng);

    const Catalogue& cat = synthCatalogue();
    SynthBuilding b;
    b.scan = synthScanName(seed);
    b.house = buildHouse(scene, b.scan);
    for (size_t i = 0; i < scene.objects.size(); ++i) {
        const SceneObject& o = scene.objects[i];
        const CategoryInfo& c = cat.categories[static_cast<size_t>(o.category)];
        b.objectInfo.push_back({o.level, o.support, c.target, c.structural});
        for (const Part& p : o.parts) b.parts.push_back({p.box, static_cast<int>(i)});
    }
    b.mesh = buildMesh(scene);

    std::vector<int> targets;
    for (size_t i = 0; i < scene.objects.size(); ++i)
        if (b.objectInfo[i].target) targets.push_back(static_cast<int>(i));
    const auto& parts = b.parts;
    SightFn sight = [&parts](const Eigen::Vector3d& a, const Eigen::Vector3d& c, int ignore) {
        return lineOfSight(parts, a, c, ignore);
    };
    GraphOptions opt;
    opt.spacing = spec.viewpointSpacing;
    ViewGraph g = buildViewGraph(scene, targets, sight, opt, graphRng);
    b.stats.goalViewpointsAdded = g.goalAdded;
    b.stats.targetsWithoutGoal = g.targetsWithoutGoal;
    b.stats.repairViewpointsAdded = g.repairAdded;

    const size_t n = g.viewpoints.size();
    for (size_t v = 0; v < n; ++v) {
        const GraphViewpoint& gv = g.viewpoints[v];
        Viewpoint vp;
        vp.id = hexId(seed, v);
        vp.pose = synthViewpointPose(gv.camera);
        vp.included = true;
        vp.height = gv.height;
        vp.visible.resize(n);
        vp.unobstructed.resize(n);
        for (size_t o = 0; o < n; ++o) {
            vp.visible[o] = g.visible[v][o] != 0;
            vp.unobstructed[o] = g.unobstructed[v][o] != 0;
        }
        b.viewpoints.push_back(std::move(vp));
        b.viewpointLevel.push_back(gv.level);
        b.viewpointOnStairs.push_back(gv.stairs);
        HousePanorama pano;
        pano.name = b.viewpoints.back().id;
        pano.index = static_cast<int>(v);
        pano.region = gv.room;
        pano.position = gv.camera;
        b.house.panoramas.push_back(pano);
    }
    return b;
}

}  // namespace proreff
