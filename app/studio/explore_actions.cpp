// The explore mode's actions: the text query, the pick and its radius, and "export what you
// see" as a PCD or PLY cloud (app/studio/scene_export.h: the shown points, floor and ceiling cut
// applied, their image colours and every colouring's scalars).
#include <fmt/core.h>

#include "app/studio/explore_mode.h"
#include "app/studio/panels.h"
#include "app/studio/scene_actions.h"
#include "app/studio/scene_export.h"
#include "app/studio/studio.h"
#include "core/errors.h"
#include "core/features/point_image_colors.h"
#include "core/geometry/picking.h"

namespace proreff::app {

void ExploreMode::setQuery(Studio& s, const std::string& text) {
    if (!s.data().hasCloud()) throw UsageError("no feature cloud loaded: nothing to query");
    if (text.empty()) throw UsageError("empty query");
    similarity_->query(s, text);  // a word the text side lacks throws here: nothing changed
    StudioState& st = s.state();
    st.queryText = text;
    st.similarityOfPick = false;
    // In the cells colouring a new query re-scores the cells.
    if (st.color != cells_->name()) st.color = similarity_->name();
    refreshShownColoring(s);
}

bool ExploreMode::pickPixel(Studio& s, float x, float y) {
    const StudioState& st = s.state();
    for (const Viewport& vp : s.viewports()) {
        const float lx = x - float(vp.x);
        if (lx < 0 || lx >= float(vp.width) || y < 0 || y >= float(vp.height)) continue;
        const Eigen::Matrix4f vpm =
            st.camera.projection(float(vp.width) / float(vp.height)) * st.camera.view();
        const auto hit = proreff::pickPoint(s.data().positions, vpm, vp.width, vp.height, lx, y,
                                            6.f, &s.visibility());
        if (!hit) {
            s.notify(fmt::format("pick {:.0f} {:.0f}: no point there", x, y));
            return false;
        }
        pickPoint(s, *hit);
        return true;
    }
    s.notify(fmt::format("pick {:.0f} {:.0f}: no view there (the panels' column)", x, y));
    return false;
}

void ExploreMode::pickPoint(Studio& s, size_t index) {
    const SceneData& d = s.data();
    if (!d.hasCloud() || index >= d.positions.size())
        throw UsageError(fmt::format("point {} out of range: the cloud has {} points", index,
                                     d.positions.size()));
    const StoredFeatureCloud& cloud = *d.cloud;
    PickedPoint p;
    p.index = index;
    p.position = d.positions[index];
    p.viewpoint = cloud.meta().viewpoints[size_t(cloud.viewpoints()[index])];
    StudioState& st = s.state();
    st.pick = p;
    st.similarityOfPick = true;  // the text query stays the cells colouring's
    similarity_->toPoint(s, index);
    // The similarity now; with fields, their predictions when they are ready (then shown).
    st.color = similarity_->name();
    prediction_->clear();
    prediction_->request(s);
    std::string pixel = "off screen";
    if (const auto px = pointPixel(s, index))
        pixel = fmt::format("{:.1f} {:.1f}", px->x(), px->y());
    const std::string place = pickPlace(s);
    s.notify(fmt::format("picked point {} ({:.2f}, {:.2f}, {:.2f}) viewpoint {} at pixel {}{}",
                         index, p.position.x(), p.position.y(), p.position.z(), p.viewpoint, pixel,
                         place.empty() ? "" : " " + place));
}

void ExploreMode::clearPick(Studio& s) {
    s.state().pick.reset();
}

void ExploreMode::setRadius(Studio& s, float metres) {
    if (!(metres > 0.f)) throw UsageError("radius must be positive");
    s.state().radius = metres;
    prediction_->request(s);
}

void ExploreMode::exportCloud(Studio& s, const std::filesystem::path& file) {
    if (!s.data().hasCloud()) throw UsageError("no feature cloud loaded: nothing to export");
    s.settle();  // what is shown, the predictions included
    std::vector<CloudScalar> scalars;
    for (const Coloring* c : colorings())
        for (CloudScalar& sc : c->exportScalars(s)) scalars.push_back(std::move(sc));
    // Written off the UI thread (reading the image colours and writing take seconds on a big
    // building); the cloud stays put meanwhile: whatever replaces it waits for the studio's jobs.
    struct Done {
        std::vector<std::string> notices;
        std::vector<Eigen::Vector3f> rgb;  ///< the colours it read (kept for the rgb colouring)
    };
    s.jobs().start(
        "export", "exporting " + file.string(),
        [data = &s.data(), visible = s.visibility(), file, rgb = rgb_->colors(),
         scalars = std::move(scalars)] {
            Done done;
            if (rgb.empty()) {
                try {
                    done.rgb = pointColorsFromImages(data->folder.root, data->scan, *data->cloud);
                } catch (const DataError& e) {  // no colour images: the file has no colour field
                    done.notices.push_back(fmt::format("export: no colours ({})", e.what()));
                }
            }
            const CloudExport cloud =
                sceneCloudExport(*data, visible, rgb.empty() ? done.rgb : rgb, scalars);
            writeCloudFile(file, cloud);  // its DataError names the file
            std::string names = "height, floor";
            for (const CloudScalar& sc : scalars) names += ", " + sc.name;
            done.notices.push_back(
                fmt::format("exported {} points ({}{}) to {}", cloud.positions.size(),
                            cloud.colors.empty() ? "" : "rgb, ", names, file.string()));
            return done;
        },
        [this, &s](Done done) {
            // The colours of the cloud it read: whatever replaces the cloud waits for the export.
            if (!done.rgb.empty()) rgb_->adopt(std::move(done.rgb));
            for (const std::string& n : done.notices) s.notify(n);
        });
}

}  // namespace proreff::app
