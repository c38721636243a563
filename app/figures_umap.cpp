#include "app/figures_umap.h"

#include <fmt/core.h>

#include <opencv2/imgproc.hpp>
#include <optional>

#include "core/errors.h"
#include "core/eval/field_evaluation.h"
#include "core/eval/umap_scene.h"
#include "core/field/field_io.h"
#include "core/viz/charts.h"
#include "core/viz/image_ops.h"
#include "core/world/data_folder.h"

namespace proreff::app {

namespace fs = std::filesystem;

namespace {

constexpr int kPanel = 560;

std::optional<LoadedField> loadIfGiven(const fs::path& path, int dim, const std::string& what) {
    if (path.empty()) return std::nullopt;
    if (!fs::exists(path)) throw DataError(path.string(), "no such model file");
    return loadField(path, dim, what);
}

/// The panels of the scene's sets on one frame (the bounds of every point).
cv::Mat drawPanels(const UmapScene& scene) {
    Eigen::Vector2f lo(1e30f, 1e30f), hi(-1e30f, -1e30f);
    for (const UmapSet& s : scene.sets)
        for (Eigen::Index i = 0; i < s.points.rows(); ++i) {  // centroids lie among them
            lo = lo.cwiseMin(s.points.row(i).transpose());
            hi = hi.cwiseMax(s.points.row(i).transpose());
        }
    const Eigen::Vector2f span = (hi - lo).cwiseMax(1e-6f);
    const auto at = [&](const Eigen::Vector2f& p) {
        const Eigen::Vector2f u = (p - lo).cwiseQuotient(span);
        return cv::Point(int(20 + u.x() * (kPanel - 40)), int(20 + (1 - u.y()) * (kPanel - 40)));
    };
    std::vector<cv::Mat> panels;
    for (const UmapSet& s : scene.sets) {
        cv::Mat img(kPanel, kPanel, CV_8UC3, cv::Scalar(255, 255, 255));
        for (const UmapSet& other : scene.sets)
            if (&other != &s)
                for (Eigen::Index i = 0; i < other.points.rows(); ++i)
                    cv::circle(img, at(other.points.row(i).transpose()), 2,
                               cv::Scalar(215, 215, 215), cv::FILLED, cv::LINE_AA);
        for (Eigen::Index i = 0; i < s.points.rows(); ++i)
            cv::circle(img, at(s.points.row(i).transpose()), 3,
                       chartColor(size_t(s.cluster[size_t(i)])), cv::FILLED, cv::LINE_AA);
        for (Eigen::Index c = 0; c < s.centroids.rows(); ++c) {
            if (!s.centroids.row(c).allFinite()) continue;  // an empty cluster
            const cv::Point p = at(s.centroids.row(c).transpose());
            cv::circle(img, p, 10, chartColor(size_t(c)), cv::FILLED, cv::LINE_AA);
            cv::circle(img, p, 11, cv::Scalar(0, 0, 0), 2, cv::LINE_AA);
        }
        panels.push_back(withTitle(img,
                                   fmt::format("{}: {} points, spread {:.2f} rad", s.name,
                                               s.points.rows(), s.meanAngleToCentroid),
                                   26));
    }
    return sideBySide(panels);
}

}  // namespace

fs::path writeUmapFigure(const UmapFigureOptions& o) {
    const std::string scan = scanOrFirstOfSplit(openDataFolder(o.data), o.split, o.scan);
    const std::vector<EvalScene> scenes = openEvalScenes(o.data, {scan}, o.encoder);
    const StoredFeatureCloud& cloud = *scenes.front().cloud;
    UmapSceneOptions uo;
    uo.radius = o.radius;
    uo.seed = o.seed;
    uo.threads = o.threads;
    fs::create_directories(o.outDir);
    if (o.model.empty() && o.base.empty()) {
        uo.cap = 2000;
        const fs::path out = o.outDir / ("umap_" + scan + ".png");
        writePng(out.string(), drawPanels(umapCloudScene(cloud, uo)));
        return out;
    }
    const std::string what = fmt::format("the {} feature cloud of {}", o.encoder, scan);
    std::optional<LoadedField> model = loadIfGiven(o.model, cloud.dim(), what);
    std::optional<LoadedField> base = loadIfGiven(o.base, cloud.dim(), what);
    if (model && !model->align)
        throw DataError(o.model.string(),
                        "has no alignment network: --model must be the aligned "
                        "model (give a base model with --base)");
    FieldPredictor predictor(base ? &base->field : nullptr, model ? &model->field : nullptr,
                             model ? &*model->align : nullptr, o.threads);
    const UmapScene scene = umapQueryScene(cloud, predictor, uo);
    const fs::path out = o.outDir / "umap.png";
    writePng(
        out.string(),
        withTitle(drawPanels(scene),
                  fmt::format("UMAP, one query of {} viewpoint {}: GT within {} m, "
                              "predictions at its offsets, circles = each cluster's mean position",
                              scan, scene.viewpoint, o.radius),
                  28));
    return out;
}

}  // namespace proreff::app
