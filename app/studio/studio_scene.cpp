// Studio: loading, floors, layers, camera and colouring (keeps the GPU buffers in step).
#include <fmt/core.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "app/studio/studio.h"
#include "core/errors.h"
#include "core/features/pca.h"
#include "core/features/point_image_colors.h"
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
    cellFieldChoice_ = -1;
    cellKey_.clear();
    cellScores_.reset();
}

void Studio::uploadScene() {
    context_->makeCurrent();
    view_->setMesh(floorMesh(data_, state_.floor));
    view_->setPoints(data_.positions);
    pcaColors_.clear();
    rgbColors_.clear();
    scalars_.clear();
    encoder_.reset();
    queryVector_.resize(0);
    state_.queryText.clear();
    cellMap_.reset();
    cellScores_.reset();
    cellKey_.clear();
    state_.pick.reset();
    view_->setPickMarker(std::nullopt);
    refreshVisibility();
    refreshColors();
}

void Studio::refreshVisibility() {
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

void Studio::refreshColors() {
    if (!data_.hasCloud()) return;
    context_->makeCurrent();
    const StoredFeatureCloud& cloud = *data_.cloud;
    const size_t slots = std::max<size_t>(1, fields_.size());
    if (state_.color == ColorMode::Cells) refreshCellScores();
    auto pcaColors = [&]() -> const std::vector<Eigen::Vector3f>& {
        if (pcaColors_.empty()) {
            pcaColors_ =
                pcaColorsHalf(fitPcaHalf(cloud.embeddings().data(), cloud.size(), cloud.dim()),
                              cloud.embeddings().data(), cloud.size(), cloud.dim());
        }
        return pcaColors_;
    };
    for (size_t s = 0; s < slots; ++s) {
        PointRenderer& r = view_->points(s);
        r.setColormap(state_.colormap);
        r.setPointSize(state_.pointSize);
        switch (state_.color) {
            case ColorMode::Rgb:
                if (rgbColors_.empty()) {
                    try {
                        rgbColors_ = pointColorsFromImages(data_.folder.root, data_.scan, cloud);
                    } catch (const DataError& e) {
                        notify(fmt::format("no RGB colours ({}); showing PCA", e.what()));
                        state_.color = ColorMode::Pca;
                        refreshColors();
                        return;
                    }
                }
                r.setColors(rgbColors_);
                break;
            case ColorMode::Pca:
                r.setColors(pcaColors());
                break;
            case ColorMode::Height: {
                std::vector<float> z(data_.positions.size());
                for (size_t i = 0; i < z.size(); ++i) z[i] = data_.positions[i].z();
                r.setScalars(z);
                float lo = INFINITY, hi = -INFINITY;
                for (size_t i = 0; i < z.size(); ++i)
                    if (visible_.empty() || visible_[i])
                        lo = std::min(lo, z[i]), hi = std::max(hi, z[i]);
                if (lo <= hi) r.setRange(lo, hi);
                break;
            }
            case ColorMode::Similarity:
            case ColorMode::Prediction: {
                const size_t source = state_.color == ColorMode::Similarity ? 0 : s + 1;
                if (source < scalars_.size() && !scalars_[source].empty()) {
                    r.setScalars(scalars_[source]);
                } else {
                    r.setColoring(PointColoring::Uniform);
                }
                if (source > 0 && s < predictionStats_.size())  // each field its own range
                    r.setRange(predictionStats_[s].lo, predictionStats_[s].hi);
                else
                    r.setRange(state_.rangeLo, state_.rangeHi);
                break;
            }
            case ColorMode::Cells: {
                const CellLevelScores* cells = cellScores();
                const size_t l = size_t(state_.level);
                if (cells && l < cells->points.size() && !std::isnan(cells->lo[l])) {
                    r.setScalars(cells->points[l]);
                    // Reversed: the lowest D (the most promising cell) at the bright end.
                    const float lo = cells->lo[l], hi = cells->hi[l];
                    r.setRange(hi > lo ? hi : lo + 1e-3f, lo);
                } else {
                    r.setColoring(PointColoring::Uniform);
                }
                break;
            }
        }
    }
}

void Studio::selectScan(const std::string& scan) {
    waitBackground();
    requireScan(data_.folder, scan);
    loadScan(data_, data_.folder.root, scan,
             data_.encoder.empty() ? options_.encoder : data_.encoder);
    state_.floor = -1;
    uploadScene();
    loadFields();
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
    notify(fmt::format("encoder {}: {} points", encoder, data_.positions.size()));
}

void Studio::setColorMode(ColorMode mode) {
    if (mode == ColorMode::Prediction && fields_.empty())
        throw UsageError("colouring by prediction needs a field (--model)");
    if (mode == ColorMode::Cells && fields_.empty() && std::string(this->mode().name()) != "agents")
        throw UsageError(
            "colouring by cells needs a field (--model FIELD.safetensors) and a text query");
    state_.color = mode;
    refreshColors();
}

void Studio::setFloor(int floor) {
    if (floor < -1 || floor >= data_.floorCount())
        throw UsageError(fmt::format("floor {} out of range: the scan has {} (0..{}, or all)",
                                     floor, data_.floorCount(), data_.floorCount() - 1));
    state_.floor = floor;
    context_->makeCurrent();
    view_->setMesh(floorMesh(data_, floor));
    refreshVisibility();
    if (state_.color == ColorMode::Height) refreshColors();
}

void Studio::setLayer(const std::string& name, bool on) {
    bool* layer = layerByName(state_.layers, name);
    if (!layer) {
        std::string known;
        for (const auto& n : layerNames()) known += (known.empty() ? "" : ", ") + n;
        throw UsageError(fmt::format("unknown layer '{}' (known: {})", name, known));
    }
    *layer = on;
    context_->makeCurrent();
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

void Studio::setColormap(const std::string& name) {
    colormapLut(name);  // throws UsageError listing the maps
    state_.colormap = name;
    refreshColors();
}

void Studio::setRange(float lo, float hi) {
    if (!std::isfinite(lo) || !std::isfinite(hi) || !(lo < hi))
        throw UsageError(fmt::format("range needs LO < HI, got {} {}", lo, hi));
    state_.rangeLo = lo;
    state_.rangeHi = hi;
    refreshColors();
}

void Studio::setRadius(float metres) {
    if (!(metres > 0.f)) throw UsageError("radius must be positive");
    state_.radius = metres;
    requestPrediction();
}

void Studio::setCeilingCut(bool on, float height) {
    if (!(height > 0.f)) throw UsageError("cut height must be positive");
    state_.cutCeiling = on;
    state_.cutHeight = height;
    context_->makeCurrent();
    refreshVisibility();
}

void Studio::setPointSize(float pixels) {
    state_.pointSize = std::clamp(pixels, 1.f, 32.f);
    refreshColors();
}

void Studio::setMode(const std::string& name) {
    for (size_t i = 0; i < modes_.size(); ++i) {
        if (name == modes_[i]->name()) {
            const bool changed = mode_ != int(i);
            mode_ = int(i);
            if (changed && state_.color == ColorMode::Cells) refreshColors();
            return;
        }
    }
    throw UsageError(fmt::format("unknown mode '{}'", name));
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
