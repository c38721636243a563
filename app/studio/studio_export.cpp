// Studio: "export what you see" as a PCD or PLY cloud (app/studio/scene_export.h): the shown
// points (floor and ceiling cut applied), their image colours and every scalar the studio has
// computed (similarity, each field's prediction, the cells' D per level).
#include <fmt/core.h>

#include "app/studio/background_job.h"
#include "app/studio/scene_export.h"
#include "app/studio/studio.h"
#include "core/errors.h"
#include "core/features/point_image_colors.h"

namespace proreff::app {

void Studio::exportCloud(const std::filesystem::path& file) {
    if (!data_.hasCloud()) throw UsageError("no feature cloud loaded: nothing to export");
    settle();  // what is shown, the predictions included
    std::vector<CloudScalar> scalars;
    if (quantities_.similarity.hasValues())
        scalars.push_back({"similarity", quantities_.similarity.scalars()});
    const auto& prediction = quantities_.prediction;
    for (size_t f = 0; f < fields_.size() && f < prediction.size(); ++f) {
        if (!prediction[f].hasValues()) continue;
        std::string name = fields_[f].loaded.info.align ? "prediction_aligned" : "prediction_base";
        for (const CloudScalar& s : scalars)
            if (s.name == name) name += "_" + std::to_string(f);
        scalars.push_back({name, prediction[f].scalars()});
    }
    if (cellScores_)
        for (size_t l = 0; l < cellScores_->points.size(); ++l)
            scalars.push_back({cellScalarName(cellScores_->radii[l]), cellScores_->points[l]});
    // Written off the UI thread (reading the image colours and writing take seconds on a big
    // building); the cloud stays put meanwhile: whatever replaces it waits (waitBackground).
    ExportJob job;
    job.file = file;
    job.result = std::async(
        std::launch::async, [data = &data_, visible = visible_, file,
                             rgb = quantities_.rgb.colors(), scalars = std::move(scalars)] {
            ExportJob::Done done;
            if (rgb.empty()) {
                try {
                    done.rgb = pointColorsFromImages(data->folder.root, data->scan, *data->cloud);
                } catch (const DataError& e) {  // no colour images: the file has no colour field
                    done.notices.push_back(fmt::format("export: no colours ({})", e.what()));
                }
            }
            const CloudExport cloud =
                sceneCloudExport(*data, visible, rgb.empty() ? done.rgb : rgb, scalars);
            writeCloudFile(file, cloud);
            std::string names = "height, floor";
            for (const CloudScalar& s : scalars) names += ", " + s.name;
            done.notices.push_back(
                fmt::format("exported {} points ({}{}) to {}", cloud.positions.size(),
                            cloud.colors.empty() ? "" : "rgb, ", names, file.string()));
            return done;
        });
    exportJob_ = std::move(job);
}

void Studio::finishExport(bool wait, bool rethrow) {
    std::optional<ExportJob> job = takeFinished(exportJob_, wait);
    if (!job) return;
    try {
        ExportJob::Done done = job->result.get();
        // The colours of the cloud it read: whatever replaces the cloud waits for the export.
        if (!done.rgb.empty() && !quantities_.rgb.hasValues())
            quantities_.rgb.setColors(std::move(done.rgb));
        for (const std::string& n : done.notices) notify(n);
    } catch (const std::exception& e) {
        if (rethrow) throw;
        notify(fmt::format("export to {} failed: {}", job->file.string(), e.what()));
    }
}

}  // namespace proreff::app
