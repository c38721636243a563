#include "app/figures_search.h"

#include <fmt/core.h>

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <set>

#include "core/errors.h"
#include "core/features/encoder_role.h"
#include "core/search/agent_factory.h"
#include "core/search/challenge_check.h"
#include "core/search/challenge_io.h"
#include "core/search/path_figure.h"
#include "core/search/search_episode.h"
#include "core/search/simulator.h"
#include "core/viz/colormap.h"
#include "core/viz/image_ops.h"
#include "renderer/figure_scenes.h"

namespace proreff::app {
namespace {

namespace fs = std::filesystem;

const Eigen::Vector3f kStartColor{0.f, 0.75f, 0.f}, kGoalColor{0.9f, 0.f, 0.f};
const Eigen::Vector3f kUnscored{0.82f, 0.82f, 0.82f};
const std::string kHeatMap = "magma", kScoreMap = "viridis";

Eigen::Vector3f colorOf(const std::string& agent, size_t index) {
    const std::vector<float> c = pathColor(agent, index);
    return {c[0], c[1], c[2]};
}

const Challenge& findChallenge(const ChallengeSet& set, const std::string& id,
                               const fs::path& file) {
    if (set.challenges.empty()) throw DataError(file.string(), "holds no challenge");
    if (id.empty()) return set.challenges.front();
    for (const Challenge& c : set.challenges)
        if (c.id == id) return c;
    std::string known;
    for (size_t i = 0; i < set.challenges.size() && i < 8; ++i)
        known += (i ? ", " : "") + set.challenges[i].id;
    throw UsageError("figures: no challenge " + id + " in " + file.string() + " (it holds " +
                     known + (set.challenges.size() > 8 ? ", ..." : "") + ")");
}

/// Crosses (start: plus, goals: X) as segments lifted above the cloud.
std::vector<LineSegment> markerSegments(const PathFigureData& d, float lift, float s) {
    std::vector<LineSegment> out;
    const Eigen::Vector3f up(0, 0, lift);
    const Eigen::Vector3f a = d.start + up;
    for (float o : {-0.05f, 0.f, 0.05f}) {
        out.push_back({a + Eigen::Vector3f(-s, o, 0), a + Eigen::Vector3f(s, o, 0), kStartColor});
        out.push_back({a + Eigen::Vector3f(o, -s, 0), a + Eigen::Vector3f(o, s, 0), kStartColor});
    }
    for (const Eigen::Vector3f& g : d.goals) {
        const Eigen::Vector3f b = g + up;
        for (float o : {-0.05f, 0.f, 0.05f}) {
            out.push_back(
                {b + Eigen::Vector3f(-s, -s + o, 0), b + Eigen::Vector3f(s, s + o, 0), kGoalColor});
            out.push_back(
                {b + Eigen::Vector3f(-s, s + o, 0), b + Eigen::Vector3f(s, -s + o, 0), kGoalColor});
        }
    }
    return out;
}

/// Each path as a polyline, a few centimetres apart (so overlapping paths stay visible), each
/// drawn three times side by side to make it thicker.
std::vector<LineSegment> pathSegments(const PathFigureData& d, float lift) {
    std::vector<LineSegment> out;
    for (size_t k = 0; k < d.paths.size(); ++k) {
        const AgentPathLine& p = d.paths[k];
        const Eigen::Vector3f shift(0.12f * float(k), 0.12f * float(k), lift);
        const Eigen::Vector3f color = colorOf(p.agent, k);
        for (size_t i = 1; i < p.nodes.size(); ++i)
            for (float w : {-0.04f, 0.f, 0.04f}) {
                const Eigen::Vector3f o = shift + Eigen::Vector3f(w, -w, 0);
                out.push_back({p.nodes[i - 1] + o, p.nodes[i] + o, color});
            }
    }
    return out;
}

/// The decision's position (a black plus) and a black square around the chosen cell.
std::vector<LineSegment> decisionSegments(const PathFigureData& d, float lift, float s,
                                          float cellSize) {
    std::vector<LineSegment> out;
    const Eigen::Vector3f black = Eigen::Vector3f::Zero(), up(0, 0, 2 * lift);
    if (d.scoredAt.allFinite()) {
        const Eigen::Vector3f a = d.scoredAt + up;
        out.push_back({a + Eigen::Vector3f(-s, 0, 0), a + Eigen::Vector3f(s, 0, 0), black});
        out.push_back({a + Eigen::Vector3f(0, -s, 0), a + Eigen::Vector3f(0, s, 0), black});
    }
    if (d.chosenCenter.allFinite()) {
        const Eigen::Vector3f c(d.chosenCenter.x(), d.chosenCenter.y(), d.scoredAt.z() + up.z());
        for (float inset : {0.f, 0.06f}) {
            const float h = cellSize / 2 - inset;
            const Eigen::Vector3f p[4] = {
                c + Eigen::Vector3f(-h, -h, 0), c + Eigen::Vector3f(h, -h, 0),
                c + Eigen::Vector3f(h, h, 0), c + Eigen::Vector3f(-h, h, 0)};
            for (int i = 0; i < 4; ++i) out.push_back({p[i], p[(i + 1) % 4], black});
        }
    }
    return out;
}

/// Frames the cloud and the chosen cell, north up, seen steeply from above.
OrbitCamera figureCamera(const PathFigureData& d, float cellSize) {
    Eigen::Vector3f lo = d.boxMin, hi = d.boxMax;
    if (d.chosenCenter.allFinite()) {
        const Eigen::Vector3f half(cellSize / 2, cellSize / 2, 0);
        lo = lo.cwiseMin(Eigen::Vector3f(d.chosenCenter - half));
        hi = hi.cwiseMax(Eigen::Vector3f(d.chosenCenter + half));
        lo.z() = d.boxMin.z();
        hi.z() = d.boxMax.z();
    }
    OrbitCamera cam;
    cam.frame(lo, hi);
    cam.yaw = -1.5708f;  // north up
    cam.pitch = 1.2f;
    cam.distance *= 0.8f;
    return cam;
}

/// A rendered panel with a colour bar (or a legend) on its right and a title.
cv::Mat framedPanel(const cv::Mat& image, const std::string& title, const std::string& map,
                    float lo, float hi, const std::string& caption = "") {
    cv::Mat framed(image.rows, image.cols + 120, CV_8UC3, cv::Scalar(255, 255, 255));
    image.copyTo(framed(cv::Rect(0, 0, image.cols, image.rows)));
    if (!map.empty())
        drawColorBar(framed, cv::Rect(image.cols + 12, 40, 24, image.rows - 80), map, lo, hi, 6,
                     caption);
    return withTitle(framed, title);
}

cv::Scalar toScalar(const Eigen::Vector3f& c) {
    return cv::Scalar(255 * c.x(), 255 * c.y(), 255 * c.z());
}

void drawLegend(cv::Mat& panel, const PathFigureData& d, int x) {
    int y = 60;
    auto row = [&](const cv::Scalar& color, const std::string& label) {
        cv::rectangle(panel, cv::Rect(x, y - 8, 26, 8), color, cv::FILLED);
        cv::putText(panel, label, {x, y + 14}, cv::FONT_HERSHEY_SIMPLEX, 0.38, cv::Scalar(0, 0, 0),
                    1, cv::LINE_AA);
        y += 44;
    };
    for (size_t k = 0; k < d.paths.size(); ++k) {
        const AgentPathLine& p = d.paths[k];
        row(toScalar(colorOf(p.agent, k)),
            fmt::format("{} {} {:.0f}m", p.agent, p.success ? "ok" : "fail", p.pathLength));
    }
    row(toScalar(kStartColor), "start");
    row(toScalar(kGoalColor), "goals");
}

cv::Mat stackRows(const std::vector<cv::Mat>& rows, int gap) {
    int width = 0;
    for (const cv::Mat& r : rows) width = std::max(width, r.cols);
    std::vector<cv::Mat> padded;
    for (size_t i = 0; i < rows.size(); ++i) {
        cv::Mat p(rows[i].rows + (i + 1 < rows.size() ? gap : 0), width, CV_8UC3,
                  cv::Scalar(255, 255, 255));
        rows[i].copyTo(p(cv::Rect(0, 0, rows[i].cols, rows[i].rows)));
        padded.push_back(p);
    }
    cv::Mat out;
    cv::vconcat(padded, out);
    return out;
}

}  // namespace

std::vector<float> pathColor(const std::string& agent, size_t index) {
    if (agent.rfind("qf", 0) == 0) return {1.f, 0.5f, 0.f};
    if (agent == "proreff") return {0.f, 0.35f, 1.f};
    const float palette[][3] = {{0.9f, 0.f, 0.9f}, {0.f, 0.8f, 0.8f}, {0.5f, 0.25f, 0.f}};
    const float* c = palette[index % 3];
    return {c[0], c[1], c[2]};
}

fs::path writeSearchPathFigure(const SearchPathFigureOptions& o) {
    const ChallengeSet set = readChallenges(o.challenges);
    checkChallenges(o.data, set);
    const Challenge& challenge = findChallenge(set, o.challenge, o.challenges);
    if (o.agents.empty()) throw UsageError("figures: --agents names no agent");
    AgentParams params;
    params.model = o.model;
    params.seed = o.seed;
    std::set<std::string> encoders{kDinoRole};
    std::vector<EpisodeSpec> specs;
    std::vector<std::unique_ptr<Agent>> agents;  // as `search` makes them (search_episode.h)
    for (const std::string& name : o.agents) {
        specs.push_back({name, params.tau, o.seed});
        agents.push_back(makeEpisodeAgent(specs.back(), params));
        for (const std::string& e : agentEncoders(name)) encoders.insert(e);
    }
    SearchWorldOptions wo;
    wo.encoders.assign(encoders.begin(), encoders.end());
    wo.goals = false;
    const SearchWorld world(o.data, challenge.scan, wo);
    EpisodeOptions eo;
    eo.maxSteps = o.maxSteps;
    std::vector<Episode> episodes;
    for (size_t i = 0; i < agents.size(); ++i)
        episodes.push_back(runSearchEpisode(world, challenge, specs[i], *agents[i], eo));

    PathFigureOptions po;
    po.cellSize = params.cellSize;
    const PathFigureData d = buildPathFigureData(world, challenge, episodes, "proreff", po);
    const OrbitCamera cam = figureCamera(d, float(params.cellSize));
    const float extent = (d.boxMax - d.boxMin).head<2>().maxCoeff();
    const float lift = 0.05f * std::max(1.f, d.boxMax.z() - d.boxMin.z());
    const std::vector<LineSegment> marks = markerSegments(d, lift, std::max(0.3f, extent / 60));
    const int w = o.panelWidth, h = o.panelHeight;
    const std::string where = fmt::format("{} (\"{}\", {})", challenge.id, challenge.target,
                                          challenge.multiFloor ? "multi-floor" : "single floor");

    // (a) the accumulated cloud, shaded by height in greys, with the paths.
    CloudStyle grey;
    const float z0 = d.boxMin.z(), dz = std::max(0.1f, d.boxMax.z() - d.boxMin.z());
    for (const Eigen::Vector3f& p : d.positions) {
        const float t = 0.55f + 0.35f * (p.z() - z0) / dz;
        grey.colors.push_back(Eigen::Vector3f::Constant(t));
    }
    std::vector<LineSegment> overlay = pathSegments(d, lift);
    overlay.insert(overlay.end(), marks.begin(), marks.end());
    cv::Mat a = framedPanel(renderCloud(d.positions, grey, cam, w, h, overlay),
                            fmt::format("(a) {}: agent paths, observed cloud", where), "", 0, 0);
    drawLegend(a, d, w + 8);

    // (b) the query-similarity heatmap.
    CloudStyle heat;
    heat.scalars = d.similarity;
    heat.colormap = kHeatMap;
    heat.lo = 0.f;
    heat.hi = std::max(0.05f, *std::max_element(d.similarity.begin(), d.similarity.end()));
    const cv::Mat b = framedPanel(
        renderCloud(d.positions, heat, cam, w, h, marks),
        fmt::format("(b) cosine similarity to \"{}\" (max {:.2f})", challenge.target, heat.hi),
        kHeatMap, heat.lo, heat.hi, "cosine");

    std::vector<cv::Mat> panels{a, b};
    std::vector<LineSegment> scoreMarks = marks;
    const std::vector<LineSegment> at =
        decisionSegments(d, lift, std::max(0.3f, extent / 60), float(params.cellSize));
    scoreMarks.insert(scoreMarks.end(), at.begin(), at.end());
    for (size_t l = 0; l < d.cellScores.size(); ++l) {
        CloudStyle score;
        for (float s : d.cellScores[l])
            score.colors.push_back(
                std::isfinite(s) ? colormap(kScoreMap, (s - d.scoreMin) / (d.scoreMax - d.scoreMin))
                                 : kUnscored);
        const double radius = l < params.radii.size() ? params.radii[l] : NAN;
        panels.push_back(
            framedPanel(renderCloud(d.positions, score, cam, w, h, scoreMarks),
                        fmt::format("({}) ProReFF step {} ({}): Wasserstein D per cell, r = {:g} m",
                                    char('c' + l), d.scoredStep, d.scoredMode, radius),
                        kScoreMap, d.scoreMin, d.scoreMax, "Wasserstein D"));
    }
    if (d.cellScores.empty())
        fmt::print(stderr, "no ProReFF explore decision with cell scores on {}: no score panels\n",
                   challenge.id);
    std::vector<cv::Mat> rows;
    for (size_t i = 0; i < panels.size(); i += 2)
        rows.push_back(
            sideBySide(std::vector<cv::Mat>(panels.begin() + long(i),
                                            panels.begin() + long(std::min(i + 2, panels.size()))),
                       8));
    fs::create_directories(o.outDir);
    const fs::path file = o.outDir / ("search_paths_" + challenge.id + ".png");
    const std::string caption =
        d.cellScores.empty()
            ? "no ProReFF explore decision with cell scores"
            : std::string(
                  "(c), (d): lower D = nearer the field's predicted context; grey: "
                  "unscored (visited or < K points); black: the agent and its chosen "
                  "cell");
    writePng(file.string(), withTitle(stackRows(rows, 8), caption, 26));
    for (const Episode& e : episodes)
        fmt::print("{}: {} after {} steps, path {:.1f} m, SPL {:.3f}\n", e.agent, e.stopReason,
                   e.steps, e.pathLength, e.spl);
    return file;
}

}  // namespace proreff::app
