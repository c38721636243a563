// Studio: loading, floors, layers, camera and colouring (keeps the GPU buffers in step).
#include <fmt/core.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "app/studio/cells_coloring.h"
#include "app/studio/studio.h"
#include "core/errors.h"
#include "core/geometry/grid_cells.h"
#include "core/synthhouse/field_provenance.h"
#include "core/viz/colormap.h"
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

void Studio::loadFields() {
    waitBackground();
    fields_.clear();
    const int dim = data_.hasCloud() ? data_.cloud->dim() : 0;
    auto add = [&](const std::filesystem::path& p, const char* fallback) {
        if (p.empty()) return;
        LoadedField loaded = loadField(p, dim, "the feature cloud");
        // The studio inspects foreign fields too, but says so loudly (search and eval-field
        // refuse them without --allow-foreign-field).
        const std::string mismatch =
            hasData() ? fieldProvenanceMismatch(loaded.info, data_.folder.root) : "";
        if (!mismatch.empty()) {
            const std::string warning = fmt::format("WARNING: {} does not fit {}: {}", p.string(),
                                                    data_.folder.root.string(), mismatch);
            fmt::print(stderr, "{}\n", warning);
            notify(warning);
        }
        std::string label =
            fmt::format("{} ({})", loaded.info.align ? "aligned" : fallback, p.filename().string());
        fields_.push_back({std::move(label), p, std::move(loaded)});
    };
    add(options_.base, "base");
    add(options_.model, "base");
    for (Coloring* c : allColorings()) c->onFields(*this);
}

void Studio::uploadScene() {
    context_->makeCurrent();
    view_->setMesh(floorMesh(data_, state_.floor));
    view_->setPoints(data_.positions);
    // New values, the same maps and ranges (each quantity keeps what the user set).
    for (Coloring* c : allColorings()) c->onScene(*this);
    state_.queryText.clear();
    state_.similarityOfPick = false;
    state_.pick.reset();
    refreshVisibility();
}

void Studio::refreshVisibility() {
    context_->makeCurrent();
    const size_t n = data_.positions.size();
    visible_.assign(n, 1);
    bool all = true;
    for (size_t i = 0; i < n; ++i) {
        const int f = data_.pointFloor[i];
        bool on = state_.floor < 0 || f == state_.floor;
        if (on && state_.cutCeiling && f < data_.floorCount())
            on = data_.positions[i].z() <= data_.floorBase[size_t(f)] + state_.cutHeight;
        visible_[i] = on;
        all &= on;
    }
    view_->setVisibility(all ? std::vector<uint8_t>{} : visible_);
    ++visibilityVersion_;
    refreshOverlays();
}

void Studio::refreshOverlays() {
    context_->makeCurrent();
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

void Studio::refreshColoring() {
    if (!data_.hasCloud()) return;
    if (Coloring* c = coloring()) c->quantity(*this, 0);
}

Coloring* Studio::coloring() const {
    const std::vector<Coloring*> list = mode().colorings();
    for (Coloring* c : list)
        if (state_.color == c->name()) return c;
    return list.empty() ? nullptr : list.front();
}

void Studio::setColoring(const std::string& name) {
    std::string known;
    for (Coloring* c : mode().colorings()) {
        known += fmt::format("{}{}", known.empty() ? "" : ", ", c->name());
        if (name != c->name()) continue;
        if (const std::string why = c->unavailable(*this); !why.empty()) throw UsageError(why);
        state_.color = name;
        refreshColoring();
        return;
    }
    throw UsageError(fmt::format("unknown colouring '{}' (the {} mode colours by {})", name,
                                 mode().name(), known.empty() ? "nothing" : known));
}

void Studio::selectScan(const std::string& scan, std::function<void()> then) {
    requireScan(data_.folder, scan);
    loadScene(data_.folder.root, scan, false, std::move(then));
}

void Studio::loadScene(const std::filesystem::path& root, const std::string& scan,
                       bool dropBadFields, std::function<void()> then) {
    jobs_.start(
        "load", "loading scan " + scan,
        [root, scan, encoder = data_.encoder.empty() ? options_.encoder : data_.encoder] {
            SceneData d;
            loadScan(d, root, scan, encoder);
            return d;
        },
        [this, dropBadFields, then](SceneData d) {
            showScene(std::move(d), dropBadFields);
            if (then) then();
        });
}

void Studio::showScene(SceneData&& scene, bool dropBadFields) {
    waitBackground();  // the jobs read the cloud and the fields
    data_ = std::move(scene);
    options_.data = data_.folder.root;
    options_.scan = data_.scan;
    state_.floor = -1;
    uploadScene();
    try {
        loadFields();
    } catch (const std::exception& e) {  // a field of another width: the data still opens
        if (!dropBadFields) throw;
        fields_.clear();
        options_.model.clear();
        options_.base.clear();
        notify(fmt::format("fields dropped: {}", e.what()));
    }
    refreshColoring();
    frameAll();
    notifyLoaded();
}

void Studio::notifyLoaded() {
    notify(fmt::format("scan {}: {} viewpoints, {} floors, {} triangles, {} points ({})",
                       data_.scan, data_.viewpoints.size(), data_.floorCount(),
                       data_.mesh.triangleCount(), data_.positions.size(),
                       data_.encoder.empty() ? "no feature cloud" : data_.encoder));
}

void Studio::selectEncoder(const std::string& encoder) {
    waitBackground();
    loadCloud(data_, encoder);
    uploadScene();
    loadFields();
    refreshColoring();
    notify(fmt::format("encoder {}: {} points", encoder, data_.positions.size()));
}

void Studio::setFloor(int floor) {
    if (floor < -1 || floor >= data_.floorCount())
        throw UsageError(fmt::format("floor {} out of range: the scan has {} (0..{}, or all)",
                                     floor, data_.floorCount(), data_.floorCount() - 1));
    state_.floor = floor;
    context_->makeCurrent();
    view_->setMesh(floorMesh(data_, floor));
    refreshVisibility();
}

void Studio::setLayer(const std::string& name, bool on) {
    bool* layer = layerByName(state_.layers, name);
    if (!layer) {
        std::string known;
        for (const auto& n : layerNames()) known += (known.empty() ? "" : ", ") + n;
        throw UsageError(fmt::format("unknown layer '{}' (known: {})", name, known));
    }
    *layer = on;
    refreshOverlays();
}

void Studio::setCamera(float yaw, float pitch, float distance) {
    if (!(distance > 0.f)) throw UsageError("camera distance must be positive");
    state_.camera.yaw = yaw;
    state_.camera.pitch = std::clamp(pitch, -1.55f, 1.55f);
    state_.camera.distance = std::max(distance, 0.01f);
}

void Studio::flyTo(const std::string& viewpoint) {
    const int i = data_.viewpointIndex(viewpoint);
    if (i < 0)
        throw UsageError(fmt::format("scan {} has no viewpoint '{}'", data_.scan, viewpoint));
    state_.camera.target = data_.viewpoints[size_t(i)].position().cast<float>();
    state_.camera.distance = 5.f;
    state_.camera.pitch = std::max(state_.camera.pitch, 0.7f);
}

void Studio::setCeilingCut(bool on, float height) {
    if (!(height > 0.f)) throw UsageError("cut height must be positive");
    state_.cutCeiling = on;
    state_.cutHeight = height;
    refreshVisibility();
}

void Studio::setPointSize(float pixels) {
    state_.pointSize = std::clamp(pixels, 1.f, 32.f);
}

void Studio::setMode(const std::string& name) {
    for (const auto& m : modes_)
        if (name == m->name()) return enterMode(*m);
    std::string known;
    for (const auto& m : modes_) known += fmt::format("{}{}", known.empty() ? "" : ", ", m->name());
    throw UsageError(fmt::format("unknown mode '{}' (known: {})", name, known));
}

void Studio::enterMode(StudioMode& next) {
    if (&next == &mode()) return;
    for (size_t i = 0; i < modes_.size(); ++i) {
        if (modes_[i].get() != &next) continue;
        mode().leave(*this);
        mode_ = int(i);
        next.enter(*this);
        refreshColoring();
        return;
    }
    throw UsageError(fmt::format("the {} mode is not one of this studio's", next.name()));
}

void Studio::frameAll() {
    Eigen::Vector3f lo = Eigen::Vector3f::Constant(INFINITY), hi = -lo;
    for (size_t i = 0; i < data_.positions.size(); ++i) {
        if (!visible_.empty() && !visible_[i]) continue;
        lo = lo.cwiseMin(data_.positions[i]);
        hi = hi.cwiseMax(data_.positions[i]);
    }
    if (!(lo.array() <= hi.array()).all()) {
        for (const auto& p : data_.mesh.positions) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    }
    if (!(lo.array() <= hi.array()).all()) return;
    const Viewport vp = viewports().front();  // every view of a mode has the same size
    state_.camera.frame(lo, hi, float(vp.width) / float(std::max(1, vp.height)));
    state_.camera.yaw = -1.1f;
    state_.camera.pitch = 1.0f;
}

}  // namespace proreff::app

namespace proreff::app {

const AgentParams& Studio::cellParams() const {
    return proreff::app::cellParams();
}

}  // namespace proreff::app
