// Studio: opening a data folder, a trained field or a run folder while it runs (the file dialog
// and the open-* script actions). Each keeps the studio as it was when the new input is bad.
#include <fmt/core.h>

#include <utility>

#include "app/studio/agents_mode.h"
#include "app/studio/studio.h"
#include "core/errors.h"

namespace proreff::app {

void Studio::openData(const std::filesystem::path& root) {
    waitBackground();  // the jobs read the cloud and the fields
    SceneData fresh;
    loadScan(fresh, root, "", data_.encoder.empty() ? options_.encoder : data_.encoder);
    data_ = std::move(fresh);
    options_.data = root;
    options_.scan = data_.scan;
    state_.floor = -1;
    uploadScene();
    try {
        loadFields();
    } catch (const std::exception& e) {  // a field of another width: the data still opens
        fields_.clear();
        options_.model.clear();
        options_.base.clear();
        notify(fmt::format("fields dropped: {}", e.what()));
    }
    frameAll();
    notifyLoaded();
}

void Studio::openField(const std::filesystem::path& file, bool base) {
    waitBackground();
    std::filesystem::path& slot = base ? options_.base : options_.model;
    const std::filesystem::path old = std::exchange(slot, file);
    try {
        loadFields();
    } catch (...) {
        slot = old;
        loadFields();
        throw;
    }
    refreshColors();
    for (const StudioField& f : fields_)
        if (f.path == file)
            notify(fmt::format("field {}: {}, E = {}", file.string(), f.label,
                               f.loaded.field.embeddingDim()));
}

void Studio::openRuns(const std::filesystem::path& runs) {
    if (!hasData()) throw UsageError("open a data folder before a run folder");
    const StudioOptions old = options_;
    options_.runs = runs;
    options_.challenges.clear();
    options_.challenge.clear();
    try {
        openAgentsMode(*this);
    } catch (...) {
        options_ = old;
        throw;
    }
}

}  // namespace proreff::app
