#include "app/studio/cells_coloring.h"

#include <fmt/core.h>

#include <chrono>

#include "app/studio/explore_colorings.h"
#include "app/studio/panels.h"
#include "app/studio/scene_export.h"
#include "app/studio/similarity_coloring.h"
#include "app/studio/studio.h"
#include "core/errors.h"

namespace proreff::app {

namespace {

std::string levelList(const std::vector<double>& radii) {
    std::string out;
    for (double r : radii) out += fmt::format("{}r = {:.1f} m", out.empty() ? "" : ", ", r);
    return out;
}

double msSince(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

/// What a scoring job hands back: the map (its clusters cached) and the scores.
struct CellResult {
    std::unique_ptr<CellScoreMap> map;
    CellLevelScores scores;
    double mapMs = 0, ms = 0;
};

}  // namespace

CellsColoring::CellsColoring(const SimilarityColoring& similarity) : similarity_(similarity) {}
CellsColoring::~CellsColoring() = default;

std::string CellsColoring::unavailable(const Studio& s) const {
    return s.fields().empty()
               ? "colouring by cells needs a field (--model FIELD.safetensors) and a text query"
               : "";
}

PointQuantity* CellsColoring::quantity(Studio& s, int) {
    refresh(s);
    const size_t l = size_t(s.state().level);
    if (!scores_ || l >= quantities_.size() || !quantities_[l].hasValues()) return nullptr;
    return fittedToShown(s, quantities_[l]);
}

std::string CellsColoring::title(const Studio& s, int) const {
    const size_t l = size_t(s.state().level);
    if (l >= cellParams().radii.size()) return "";
    const double r = cellParams().radii[l];
    if (!scores_)
        return fmt::format("cells, r = {:.1f} m: {}", r,
                           jobs_.running("cells") ? "scoring..." : "no scores");
    return fmt::format("Wasserstein D of the cells for \"{}\", r = {:.1f} m", s.state().queryText,
                       r);
}

void CellsColoring::drawControls(Studio& s) {
    drawCellControls(s, *this);
}

void CellsColoring::drawWindow(Studio& s, const Rect& slot) {
    drawCellTable(s, *this, slot);
}

void CellsColoring::onScene(Studio&) {
    map_.reset();
    scores_.reset();
    key_.clear();
    for (PointQuantity& q : quantities_) q.clear();
}

void CellsColoring::onFields(Studio&) {
    fieldChoice_ = -1;
    scores_.reset();
    key_.clear();
    quantities_.clear();
}

std::vector<CloudScalar> CellsColoring::exportScalars(const Studio&) const {
    std::vector<CloudScalar> out;
    if (scores_)
        for (size_t l = 0; l < scores_->points.size(); ++l)
            out.push_back({cellScalarName(scores_->radii[l]), scores_->points[l]});
    return out;
}

int CellsColoring::field(const Studio& s) const {
    const auto& fields = s.fields();
    if (fields.empty()) return -1;
    if (fieldChoice_ >= 0 && size_t(fieldChoice_) < fields.size()) return fieldChoice_;
    for (size_t f = 0; f < fields.size(); ++f)
        if (fields[f].loaded.info.align) return int(f);
    return int(fields.size()) - 1;
}

void CellsColoring::setField(Studio& s, int index) {
    if (index < -1 || index >= int(s.fields().size()))
        throw UsageError(fmt::format("field {} out of range: {} loaded", index, s.fields().size()));
    fieldChoice_ = index;
    if (s.coloring() == this) quantity(s, 0);
}

const AgentParams& cellParams() {
    static const AgentParams params;
    return params;
}

void setCellLevel(Studio& s, int level) {
    const auto& radii = cellParams().radii;
    if (level < 0 || size_t(level) >= radii.size())
        throw UsageError(fmt::format("level {} out of range: the levels are 0..{} ({})", level,
                                     radii.size() - 1, levelList(radii)));
    s.state().level = level;
    refreshShownColoring(s);
    const auto* cells = dynamic_cast<const CellsColoring*>(s.coloring());
    const CellLevelScores* sc = cells ? cells->scores() : nullptr;
    if (sc && size_t(level) < sc->lo.size())
        s.notify(fmt::format("level {}: r = {:.1f} m, Wasserstein D {:.3f} .. {:.3f} over {} cells",
                             level, radii[size_t(level)], sc->lo[size_t(level)],
                             sc->hi[size_t(level)], sc->scored));
    else
        s.notify(fmt::format("level {}: r = {:.1f} m", level, radii[size_t(level)]));
}

void CellsColoring::flyTo(Studio& s, int rank) {
    if (!scores_) throw UsageError("no cell scores: colour by cells with a text query first");
    const int level = s.state().level;
    const std::vector<int> order = cellsByScore(*scores_, level);
    if (rank < 1 || rank > int(order.size()))
        throw UsageError(
            fmt::format("cell rank {}: {} cells are scored at this level", rank, order.size()));
    const Eigen::Vector3f c = scores_->cells[size_t(order[size_t(rank - 1)])].center;
    OrbitCamera& camera = s.state().camera;
    camera.target = c;
    camera.distance = 6.f;
    camera.pitch = std::max(camera.pitch, 0.8f);
    s.notify(fmt::format("flew to cell {} at ({:.2f}, {:.2f}, {:.2f})", rank, c.x(), c.y(), c.z()));
}

void CellsColoring::refresh(Studio& s) {
    const int f = field(s);
    const std::string& text = s.state().queryText;
    const bool query = !text.empty() && similarity_.queryVector().size() > 0;
    const std::string key = f < 0    ? std::string("no field")
                            : !query ? std::string("no query")
                                     : fmt::format("{}|{}", f, text);
    if (key == key_ || jobs_.running("cells")) return;  // a running job re-checks when it ends
    scores_.reset();
    for (PointQuantity& q : quantities_) q.clear();
    key_ = key;
    if (f < 0) {
        s.notify("cells: no field loaded: start the studio with --model FIELD.safetensors");
        return;
    }
    if (!query) {
        s.notify("cells: no text query: type an object name (script: query NAME)");
        return;
    }
    // Off the UI thread: the first scoring of a building builds its map (seconds). The job owns
    // the map until it is taken in; the cloud and fields stay put meanwhile.
    const std::string label = s.fields()[size_t(f)].label;
    jobs_.start(
        "cells", "scoring the cells",
        [map = std::move(map_), data = &s.data(), params = cellParams(),
         field = &s.fields()[size_t(f)].loaded.field, q = similarity_.queryVector()]() mutable {
            CellResult r;
            const auto t0 = std::chrono::steady_clock::now();
            if (!map) {
                map = buildCellScoreMap(*data, params);
                r.mapMs = msSince(t0);
            }
            r.scores = map->score(*field, q);
            r.ms = msSince(t0);
            r.map = std::move(map);
            return r;
        },
        [this, &s, key, text, label](CellResult r) {
            map_ = std::move(r.map);
            scores_ = std::move(r.scores);
            const CellLevelScores& sc = *scores_;
            if (quantities_.size() != sc.points.size()) {  // one per level, kept: a range stays
                quantities_.clear();
                for (double radius : sc.radii) {
                    quantities_.emplace_back(fmt::format("cell D r = {:.1f} m", radius));
                    quantities_.back().setReversed(true);  // the lowest D (most promising) bright
                }
            }
            for (size_t l = 0; l < sc.points.size(); ++l) quantities_[l].setScalars(sc.points[l]);
            s.notify(fmt::format(
                "cells for \"{}\" ({}): {} of {} cells scored, computed in {:.0f} ms (map {:.0f} "
                "ms, {} cells clustered)",
                text, label, sc.scored, sc.cells.size(), r.ms, r.mapMs, sc.reclustered));
            // The scores of the job's key; when the query or field moved on meanwhile, the
            // shown colouring's refresh sees another key and starts the next scoring.
            key_ = key;
            if (s.coloring() == this) quantity(s, 0);
        });
}

}  // namespace proreff::app
