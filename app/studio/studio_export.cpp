// Studio: "export what you see" as a PCD or PLY cloud (app/studio/scene_export.h): the shown
// points (floor and ceiling cut applied), their image colours and every scalar the studio has
// computed (similarity, each field's prediction, the cells' D per level).
#include <fmt/core.h>

#include "app/studio/scene_export.h"
#include "app/studio/studio.h"
#include "core/errors.h"
#include "core/features/point_image_colors.h"

namespace proreff::app {

void Studio::exportCloud(const std::filesystem::path& file) {
    if (!data_.hasCloud()) throw UsageError("no feature cloud loaded: nothing to export");
    settle();  // what is shown, the predictions included
    PointQuantity& rgb = quantities_.rgb;
    if (!rgb.hasValues()) {
        try {
            rgb.setColors(pointColorsFromImages(data_.folder.root, data_.scan, *data_.cloud));
        } catch (const DataError& e) {  // no colour images: the file has no colour field
            notify(fmt::format("export: no colours ({})", e.what()));
        }
    }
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
    const CloudExport cloud = sceneCloudExport(data_, visible_, rgb.colors(), scalars);
    writeCloudFile(file, cloud);
    std::string names = "height, floor";
    for (const CloudScalar& s : scalars) names += ", " + s.name;
    notify(fmt::format("exported {} points ({}{}) to {}", cloud.positions.size(),
                       cloud.colors.empty() ? "" : "rgb, ", names, file.string()));
}

}  // namespace proreff::app
