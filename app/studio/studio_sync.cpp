// Studio: what it derives from the state, kept in step with it (the Dear ImGui way: the actions
// change StudioState, the studio follows). The floor and ceiling-cut mask is made again when it is
// read after the floor, the cut or the scene changed; the floor's mesh and the overlays (graph,
// cells, objects, pick marker) before a frame draws, when what they show changed.
#include <Eigen/Geometry>
#include <tuple>

#include "app/studio/studio.h"
#include "core/geometry/grid_cells.h"
#include "core/world/floors.h"

namespace proreff::app {

namespace {

int objectFloor(const SceneData& d, const HouseObject& o, const std::vector<int>& order) {
    if (o.region < 0) return -1;
    const int level = d.house.regions[size_t(o.region)].level;
    for (size_t f = 0; f < order.size(); ++f)
        if (d.house.levels[size_t(order[f])].index == level) return int(f);
    return -1;
}

void appendOrientedBox(std::vector<LineSegment>& out, const HouseObject& o,
                       const Eigen::Vector3f& color) {
    const Eigen::Vector3f c = o.center.cast<float>();
    const Eigen::Vector3f a0 = o.axis0.cast<float>() * float(o.radii.x());
    const Eigen::Vector3f a1 = o.axis1.cast<float>() * float(o.radii.y());
    const Eigen::Vector3f a2 =
        o.axis0.cross(o.axis1).normalized().cast<float>() * float(o.radii.z());
    auto corner = [&](int i) {
        return Eigen::Vector3f(c + (i & 1 ? a0 : -a0) + (i & 2 ? a1 : -a1) + (i & 4 ? a2 : -a2));
    };
    for (int i = 0; i < 8; ++i)
        for (int bit : {1, 2, 4})
            if (!(i & bit)) out.push_back({corner(i), corner(i | bit), color});
}

}  // namespace

const std::vector<uint8_t>& Studio::visibility() const {
    const SceneKey key{sceneVersion_, state_.floor, state_.cutCeiling, state_.cutHeight};
    if (visibleFor_ == key) return visible_;
    const size_t n = data_.positions.size();
    visible_.assign(n, 1);
    bool& all = allVisible_;
    all = true;
    for (size_t i = 0; i < n; ++i) {
        const int f = data_.pointFloor[i];
        bool on = state_.floor < 0 || f == state_.floor;
        if (on && state_.cutCeiling && f < data_.floorCount())
            on = data_.positions[i].z() <= data_.floorBase[size_t(f)] + state_.cutHeight;
        visible_[i] = on;
        all &= on;
    }
    visibleFor_ = key;
    ++visibilityVersion_;
    return visible_;
}

size_t Studio::visibilityVersion() const {
    visibility();
    return visibilityVersion_;
}

void Studio::syncScene() {
    context_->makeCurrent();
    const auto& visible = visibility();
    const auto mesh = std::make_pair(sceneVersion_, state_.floor);
    if (meshFor_ != mesh) {
        view_->setMesh(floorMesh(data_, state_.floor));
        meshFor_ = mesh;
    }
    const OverlayKey overlays{visibilityVersion_, state_.layers.cells, state_.layers.objects,
                              state_.pick ? long(state_.pick->index) : -1L};
    if (overlaysFor_ == overlays) return;
    view_->setVisibility(allVisible_ ? std::vector<uint8_t>{} : visible);
    refreshOverlays();
    overlaysFor_ = overlays;
}

void Studio::refreshOverlays() {
    view_->setPickMarker(state_.pick ? std::optional(state_.pick->position) : std::nullopt);
    std::vector<LineSegment> edges;
    std::vector<Marker> markers;
    const auto& vps = data_.viewpoints;
    const int pickVp = state_.pick ? data_.viewpointIndex(state_.pick->viewpoint) : -1;
    for (size_t a = 0; a < vps.size(); ++a) {
        if (!vps[a].included || (state_.floor >= 0 && data_.floors[a] != state_.floor)) continue;
        const Eigen::Vector3f pa = vps[a].position().cast<float>();
        const bool picked = int(a) == pickVp;
        markers.push_back(
            {pa, picked ? Eigen::Vector3f(1.f, 0.5f, 0.f) : Eigen::Vector3f(0.2f, 0.5f, 1.f),
             picked ? 12.f : 8.f, MarkerShape::Sphere});
        for (size_t b = a + 1; b < vps.size() && b < vps[a].unobstructed.size(); ++b) {
            if (!vps[a].unobstructed[b] || !vps[b].included) continue;
            if (state_.floor >= 0 && data_.floors[b] != state_.floor) continue;
            edges.push_back({pa, vps[b].position().cast<float>(), {0.3f, 0.6f, 1.f}});
        }
    }
    view_->setGraph(edges, markers);

    std::vector<LineSegment> cells;
    if (state_.layers.cells) {
        for (const GridCell& c : occupiedCells(data_.positions, 3.f, &visible_))
            appendBoxEdges(cells, c.boxMin, c.boxMax, {0.95f, 0.85f, 0.2f});
    }
    view_->setCells(cells);

    std::vector<LineSegment> boxes;
    if (state_.layers.objects) {
        const std::vector<int> order = levelOrder(data_.house);
        for (const HouseObject& o : data_.house.objects) {
            if (state_.floor >= 0 && objectFloor(data_, o, order) != state_.floor) continue;
            const std::string& cat =
                o.category >= 0 ? data_.house.categories[size_t(o.category)].name : "";
            if (cat == "wall" || cat == "floor" || cat == "ceiling") continue;
            appendOrientedBox(boxes, o, {1.f, 0.3f, 0.8f});
        }
    }
    view_->setObjects(boxes);
}

}  // namespace proreff::app
