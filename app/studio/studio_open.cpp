// Studio: opening a data folder, a trained field or a run folder while it runs (the file dialog
// and the open-* script actions). Each keeps the studio as it was when the new input is bad.
#include <fmt/core.h>

#include <utility>

#include "app/studio/agents_mode.h"
#include "app/studio/studio.h"
#include "core/errors.h"

namespace proreff::app {

void Studio::openData(const std::filesystem::path& root) {
    const DataFolder folder = openDataFolder(root);  // a folder that is not one fails at once
    loadScene(root, folder.scans.front(), true, {});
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
    refreshShownColoring(*this);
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
        agents_->open(*this);
        enterMode(*agents_);
    } catch (...) {
        options_ = old;
        throw;
    }
}

}  // namespace proreff::app
