// Studio: loading, floors, layers, camera and colouring (keeps the GPU buffers in step).
#include <fmt/core.h>

#include <algorithm>
#include <cmath>

#include "app/studio/cells_coloring.h"
#include "app/studio/scene_actions.h"
#include "app/studio/studio.h"
#include "core/errors.h"
#include "core/synthhouse/field_provenance.h"

namespace proreff::app {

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
    view_->setPoints(data_.positions);
    ++sceneVersion_;  // the mask, the mesh and the overlays follow (studio_sync.cpp)
    // New values, the same maps and ranges (each quantity keeps what the user set).
    for (Coloring* c : allColorings()) c->onScene(*this);
    state_.queryText.clear();
    state_.similarityOfPick = false;
    state_.pick.reset();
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
        refreshShownColoring(*this);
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
    refreshShownColoring(*this);
    frameAll(*this);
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
    refreshShownColoring(*this);
    notify(fmt::format("encoder {}: {} points", encoder, data_.positions.size()));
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
        refreshShownColoring(*this);
        return;
    }
    throw UsageError(fmt::format("the {} mode is not one of this studio's", next.name()));
}

}  // namespace proreff::app
