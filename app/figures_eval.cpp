#include "app/figures_eval.h"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "core/errors.h"
#include "core/eval/eval_config.h"
#include "core/eval/eval_report.h"
#include "core/eval/field_evaluation.h"
#include "core/eval/qualitative_eval.h"
#include "core/field/field_io.h"
#include "core/viz/charts.h"
#include "core/viz/colormap.h"
#include "core/viz/image_ops.h"
#include "core/world/data_folder.h"
#include "renderer/figure_scenes.h"

namespace proreff::app {
namespace fs = std::filesystem;

namespace {

/// A configuration's chart colour, the same in every figure.
cv::Scalar configColor(const std::string& config) {
    const auto c = evalConfigFromName(config);
    return chartColor(c ? size_t(*c) : 7);
}

}  // namespace

std::vector<fs::path> writeEvalCharts(const fs::path& reportPath, const fs::path& outDir) {
    const EvalReport report = readEvalReport(reportPath);
    if (report.pointwise.empty() && report.distance.empty())
        throw DataError(reportPath.string(), "the report holds no results to draw");
    std::vector<fs::path> written;
    if (!report.pointwise.empty()) {
        std::vector<ChartSeries> series;
        for (const ConfigResult& c : report.pointwise) {
            ChartSeries s{fmt::format("{} (mean {:.3f})", c.config, c.stats.mean),
                          {},
                          {},
                          configColor(c.config)};
            for (size_t b = 0; b < c.histogram.counts.size(); ++b) {
                s.x.push_back(c.histogram.lo + (double(b) + 0.5) * c.histogram.binWidth());
                s.y.push_back(c.histogram.density(b));
            }
            series.push_back(std::move(s));
        }
        ChartAxes axes;
        axes.title = fmt::format(
            "Pointwise cosine similarity cos(mu, q_j), {} split, {} triplets per configuration",
            report.settings.split, report.pointwiseTriplets);
        axes.xLabel = "cosine similarity between the predicted mean and the true embedding";
        axes.yLabel = "density";
        axes.xMin = report.pointwise.front().histogram.lo;
        axes.xMax = report.pointwise.front().histogram.hi;
        const fs::path p = outDir / "eval_cosine_distributions.png";
        writePng(p.string(), linePlot(series, axes));
        written.push_back(p);
    }
    if (!report.distance.empty()) {
        std::vector<ChartBar> bars;
        for (const ConfigResult& c : report.distance)
            bars.push_back({c.config, c.stats.mean, c.stats.std, configColor(c.config)});
        const fs::path p = outDir / "eval_distance_bars.png";
        writePng(p.string(),
                 barChart(bars,
                          fmt::format("Angular Wasserstein distance D (K = {}, GT within {} m, "
                                      "{} queries; mean +- std, lower is better)",
                                      report.settings.k, report.settings.radius,
                                      report.queriesDrawn - report.queriesSkippedFewGt),
                          "D (radians)"));
        written.push_back(p);
    }
    return written;
}

namespace {

std::optional<LoadedField> loadOptional(const fs::path& path, int dim, const std::string& what) {
    if (path.empty()) return std::nullopt;
    if (!fs::exists(path)) throw DataError(path.string(), "no such model file");
    return loadField(path, dim, what);
}

/// Points shown from above: the neighbourhood without its ceiling (z below floor + 1.9 m).
std::vector<size_t> belowCeiling(const std::vector<Eigen::Vector3f>& positions) {
    float floorZ = 1e9f;
    for (const auto& p : positions) floorZ = std::min(floorZ, p.z());
    std::vector<size_t> keep;
    for (size_t i = 0; i < positions.size(); ++i)
        if (positions[i].z() < floorZ + 1.9f) keep.push_back(i);
    return keep;
}

template <class T>
std::vector<T> pick(const std::vector<T>& v, const std::vector<size_t>& idx) {
    std::vector<T> out;
    out.reserve(idx.size());
    for (size_t i : idx) out.push_back(v[i]);
    return out;
}

std::vector<LineSegment> crossAt(const Eigen::Vector3f& c) {
    const float s = 0.3f;
    const Eigen::Vector3f red(1, 0, 0);
    return {{c - Eigen::Vector3f(s, 0, 0), c + Eigen::Vector3f(s, 0, 0), red},
            {c - Eigen::Vector3f(0, s, 0), c + Eigen::Vector3f(0, s, 0), red},
            {c, c + Eigen::Vector3f(0, 0, 2 * s), red}};
}

}  // namespace

fs::path writeQualitativeFigure(const QualitativeFigureOptions& o) {
    const std::string scan = scanOrFirstOfSplit(openDataFolder(o.data), o.split, o.scan);
    const std::vector<EvalScene> scenes = openEvalScenes(o.data, {scan}, o.encoder);
    const StoredFeatureCloud& cloud = *scenes.front().cloud;
    const std::string what = fmt::format("the {} feature cloud of {}", o.encoder, scan);
    std::optional<LoadedField> model = loadOptional(o.model, cloud.dim(), what);
    std::optional<LoadedField> base = loadOptional(o.base, cloud.dim(), what);
    if (!model) throw UsageError("--qualitative needs --model (the aligned model)");
    if (!model->align)
        throw DataError(o.model.string(),
                        "has no alignment network: the qualitative figure "
                        "needs the aligned model as --model");
    FieldPredictor predictor(base ? &base->field : nullptr, &model->field, &*model->align,
                             o.threads);
    QualitativeOptions qo;
    qo.radius = o.radius;
    qo.seed = o.seed;
    qo.threads = o.threads;
    const QualitativeScene q = qualitativeScene(cloud, predictor, qo);

    const std::vector<size_t> shown = belowCeiling(q.positions);
    const std::vector<Eigen::Vector3f> positions = pick(q.positions, shown);
    std::vector<float> all = pick(q.trueSimilarity, shown);
    for (const auto* v : {&q.baseAgreement, &q.alignedAgreement})
        for (size_t i : shown)
            if (!v->empty()) all.push_back((*v)[i]);
    std::sort(all.begin(), all.end());
    const float lo =
        all.empty() ? 0.f : std::min(0.f, std::floor(all[all.size() / 50] * 10.f) / 10.f);
    const float hi = 1.f;

    Eigen::Vector3f boxLo = q.queryPosition, boxHi = q.queryPosition;
    for (const auto& p : positions) boxLo = boxLo.cwiseMin(p), boxHi = boxHi.cwiseMax(p);
    OrbitCamera cam;
    cam.frame(boxLo, boxHi);
    cam.yaw = -1.1f;
    cam.pitch = 1.05f;
    const auto cross = crossAt(q.queryPosition);
    const auto panel = [&](const std::vector<float>& scalars, const std::string& title) {
        CloudStyle style;
        style.scalars = pick(scalars, shown);
        style.lo = lo;
        style.hi = hi;
        style.pointSize = 3.f;
        return withTitle(renderCloud(positions, style, cam, o.panelWidth, o.panelHeight, cross),
                         title);
    };
    std::vector<cv::Mat> panels;
    panels.push_back(panel(q.trueSimilarity, "true similarity cos(q, q_j)"));
    if (!q.baseAgreement.empty())
        panels.push_back(panel(q.baseAgreement, "base: predicted vs true cos(mu_j, q_j)"));
    panels.push_back(panel(q.alignedAgreement, "aligned: predicted vs true cos(mu_j, q_j)"));
    {
        // The scene after the alignment rotation: original points in grey, p_i + R v_j coloured
        // by the true similarity.
        std::vector<Eigen::Vector3f> both = positions;
        CloudStyle style;
        style.colors.assign(both.size(), Eigen::Vector3f(0.82f, 0.82f, 0.82f));
        for (size_t i : shown) {
            both.push_back(q.alignedPositions[i]);
            const float t = (q.trueSimilarity[i] - lo) / (hi - lo);
            style.colors.push_back(colormap("viridis", t));
        }
        style.pointSize = 3.f;
        Eigen::Vector3f l = boxLo, h = boxHi;
        for (const auto& p : both) l = l.cwiseMin(p), h = h.cwiseMax(p);
        OrbitCamera wide = cam;
        wide.frame(l, h);
        wide.yaw = cam.yaw;
        wide.pitch = cam.pitch;
        panels.push_back(
            withTitle(renderCloud(both, style, wide, o.panelWidth, o.panelHeight, cross),
                      "after the alignment rotation: p_i + R(g) v_j (grey: original)"));
    }
    cv::Mat row = sideBySide(panels, 6);
    cv::Mat framed(row.rows, row.cols + 110, CV_8UC3, cv::Scalar(255, 255, 255));
    row.copyTo(framed(cv::Rect(0, 0, row.cols, row.rows)));
    drawColorBar(framed, cv::Rect(row.cols + 14, 50, 24, row.rows - 100), "viridis", lo, hi, 7,
                 "cosine");
    const fs::path out = o.outDir / "eval_qualitative.png";
    writePng(out.string(),
             withTitle(framed,
                       fmt::format("{} {}: query point {} (red cross, seed {}), the {} "
                                   "points within {} m below the ceiling",
                                   scan, o.encoder, q.queryPoint, o.seed, shown.size(), o.radius)));
    return out;
}

}  // namespace proreff::app
