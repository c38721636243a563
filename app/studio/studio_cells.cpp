// Studio: the cells colouring: the ProReFF Wasserstein score of every cell of the loaded cloud
// for the text query, per context level (core/search/cell_score_map.h). The map of the cloud and
// its cell summaries are built once per cloud; a new query or field only re-scores the cells; a
// new level only re-colours.
#include <fmt/core.h>

#include <chrono>

#include "app/studio/background_job.h"
#include "app/studio/scene_export.h"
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

}  // namespace

int Studio::cellField() const {
    if (fields_.empty()) return -1;
    if (cellFieldChoice_ >= 0 && size_t(cellFieldChoice_) < fields_.size()) return cellFieldChoice_;
    for (size_t f = 0; f < fields_.size(); ++f)
        if (fields_[f].loaded.info.align) return int(f);
    return int(fields_.size()) - 1;
}

void Studio::setCellField(int index) {
    if (index < -1 || index >= int(fields_.size()))
        throw UsageError(fmt::format("field {} out of range: {} loaded", index, fields_.size()));
    cellFieldChoice_ = index;
    refreshColoring();
}

void Studio::flyToCell(int rank) {
    if (!cellScores_) throw UsageError("no cell scores: colour by cells with a text query first");
    const std::vector<int> order = cellsByScore(*cellScores_, state_.level);
    if (rank < 1 || rank > int(order.size()))
        throw UsageError(
            fmt::format("cell rank {}: {} cells are scored at this level", rank, order.size()));
    const Eigen::Vector3f c = cellScores_->cells[size_t(order[size_t(rank - 1)])].center;
    state_.camera.target = c;
    state_.camera.distance = 6.f;
    state_.camera.pitch = std::max(state_.camera.pitch, 0.8f);
    notify(fmt::format("flew to cell {} at ({:.2f}, {:.2f}, {:.2f})", rank, c.x(), c.y(), c.z()));
}

void Studio::setLevel(int level) {
    const auto& radii = levelRadii();
    if (level < 0 || size_t(level) >= radii.size())
        throw UsageError(fmt::format("level {} out of range: the levels are 0..{} ({})", level,
                                     radii.size() - 1, levelList(radii)));
    state_.level = level;
    refreshColoring();
    const CellLevelScores* s = cellScores();
    if (s && size_t(level) < s->lo.size())
        notify(fmt::format("level {}: r = {:.1f} m, Wasserstein D {:.3f} .. {:.3f} over {} cells",
                           level, radii[size_t(level)], s->lo[size_t(level)], s->hi[size_t(level)],
                           s->scored));
    else
        notify(fmt::format("level {}: r = {:.1f} m", level, radii[size_t(level)]));
}

void Studio::refreshCellScores() {
    const int f = cellField();
    const bool query = !state_.queryText.empty() && queryVector_.size() > 0;
    const std::string key = f < 0    ? std::string("no field")
                            : !query ? std::string("no query")
                                     : fmt::format("{}|{}", f, state_.queryText);
    if (key == cellKey_ || cellJob_) return;  // a running job re-checks the key when it ends
    cellScores_.reset();
    for (PointQuantity& q : quantities_.cells) q.clear();
    cellKey_ = key;
    if (f < 0) {
        notify("cells: no field loaded: start the studio with --model FIELD.safetensors");
        return;
    }
    if (!query) {
        notify("cells: no text query: type an object name (script: query NAME)");
        return;
    }
    // Off the UI thread: the first scoring of a building builds its map (seconds). The job owns
    // the map until finishCells() takes it back; the cloud and fields stay put meanwhile.
    CellJob job;
    job.field = f;
    job.key = key;
    job.query = state_.queryText;
    job.result = std::async(std::launch::async,
                            [map = std::move(cellMap_), data = &data_, params = cellParams_,
                             field = &fields_[size_t(f)].loaded.field, q = queryVector_]() mutable {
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
                            });
    cellJob_ = std::move(job);
}

void Studio::finishCells(bool wait) {
    std::optional<CellJob> taken = takeFinished(cellJob_, wait);
    if (!taken) return;
    CellJob& job = *taken;
    CellResult r;
    try {
        r = job.result.get();
    } catch (...) {
        cellKey_.clear();
        throw;
    }
    cellMap_ = std::move(r.map);
    cellScores_ = std::move(r.scores);
    const CellLevelScores& s = *cellScores_;
    auto& quantities = quantities_.cells;
    if (quantities.size() != s.points.size()) {  // one per level, kept: a user's range stays
        quantities.clear();
        for (double r : s.radii) {
            quantities.emplace_back(fmt::format("cell D r = {:.1f} m", r));
            quantities.back().setReversed(true);  // the lowest D (most promising) bright
        }
    }
    for (size_t l = 0; l < s.points.size(); ++l) quantities[l].setScalars(s.points[l]);
    notify(
        fmt::format("cells for \"{}\" ({}): {} of {} cells scored, computed in {:.0f} ms "
                    "(map {:.0f} ms, {} cells clustered)",
                    job.query, fields_[size_t(job.field)].label, s.scored, s.cells.size(), r.ms,
                    r.mapMs, s.reclustered));
    // These are the scores of the job's key; when the query or the field moved on meanwhile,
    // refreshColoring() -> refreshCellScores() sees another key and starts the next scoring.
    cellKey_ = job.key;
    refreshColoring();
}

}  // namespace proreff::app
