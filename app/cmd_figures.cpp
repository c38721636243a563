// proreff figures: renders the figures headlessly (OSMesa): a building overview per floor, the
// feature cloud coloured by a PCA of its embeddings, and a text-query similarity heatmap; with
// --eval and/or --qualitative instead the evaluation figures (app/figures_eval.h); with
// --challenges the agent-path figure of one challenge (app/figures_search.h); with --sensitivity
// the SPL-against-knob figure (app/figures_sensitivity.h); with --loss the loss curves of
// training logs (app/figures_training.h).
#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <opencv2/imgproc.hpp>

#include "app/commands.h"
#include "app/figures_eval.h"
#include "app/figures_search.h"
#include "app/figures_sensitivity.h"
#include "app/figures_training.h"
#include "app/figures_umap.h"
#include "app/option_checks.h"
#include "core/data/text_side.h"
#include "core/errors.h"
#include "core/features/encoder_role.h"
#include "core/features/feature_store.h"
#include "core/features/pca.h"
#include "core/features/similarity.h"
#include "core/io/output_policy.h"
#include "core/matterport/house_file.h"
#include "core/matterport/images.h"
#include "core/search/agent_factory.h"
#include "core/synthhouse/building_mesh.h"
#include "core/viz/colormap.h"
#include "core/viz/image_ops.h"
#include "core/world/connectivity.h"
#include "core/world/data_folder.h"
#include "core/world/floors.h"
#include "core/world/mesh_floors.h"
#include "renderer/figure_scenes.h"
#include "renderer/gl_context.h"

namespace proreff::app {
namespace {

namespace fs = std::filesystem;

struct FiguresOptions {
    fs::path data, out = "screenshots";
    std::string scan, query = "kettle", encoder = kDinoRole;
    int width = 1280, height = 800;
    fs::path eval, model, base;
    bool qualitative = false;
    std::string split = "val";
    float radius = 3.f;
    uint64_t seed = 0;
    fs::path challenges;
    std::string challenge;
    std::vector<std::string> agents{"qf-dino", "proreff"};
    int maxSteps = 100;
    std::vector<fs::path> sensitivity;
    std::vector<fs::path> loss;
    bool umap = false;
};

std::string categoryOf(const House& house, const HouseObject& o) {
    return o.category >= 0 ? house.categories[size_t(o.category)].name : "";
}

/// A strip under a floor plan drawn at pxPerMetre: the legend of its marks (a viewpoint, a graph
/// edge) and a scale bar of whole metres.
cv::Mat withPlanLegend(const cv::Mat& plan, float pxPerMetre) {
    constexpr int kStrip = 30;
    cv::Mat out(plan.rows + kStrip, plan.cols, CV_8UC3, cv::Scalar(255, 255, 255));
    plan.copyTo(out(cv::Rect(0, 0, plan.cols, plan.rows)));
    const int y = plan.rows + kStrip / 2;
    const cv::Scalar ink(0, 0, 0), point(25, 75, 230), edge(50, 115, 255);  // RGB
    const auto text = [&](const std::string& s, int x) {
        cv::putText(out, s, {x, y + 5}, cv::FONT_HERSHEY_SIMPLEX, 0.42, ink, 1, cv::LINE_AA);
        int baseline = 0;
        return x + cv::getTextSize(s, cv::FONT_HERSHEY_SIMPLEX, 0.42, 1, &baseline).width;
    };
    int x = 10;
    cv::circle(out, {x + 5, y}, 5, point, cv::FILLED, cv::LINE_AA);
    x = text("viewpoint", x + 16) + 18;
    cv::line(out, {x, y}, {x + 24, y}, edge, 2, cv::LINE_AA);
    x = text("unobstructed pair (graph edge)", x + 30) + 18;
    const int metres = std::max(1, int(std::floor(0.15f * float(plan.cols) / pxPerMetre)));
    const int bar = int(std::lround(metres * pxPerMetre));
    const int x1 = std::max(x + 10, plan.cols - 20 - bar - 40);
    cv::line(out, {x1, y}, {x1 + bar, y}, ink, 2);
    for (int end : {x1, x1 + bar}) cv::line(out, {end, y - 5}, {end, y + 5}, ink, 2);
    text(fmt::format("{} m", metres), x1 + bar + 6);
    return out;
}

cv::Mat overviewFigure(const TriangleMesh& mesh, const House& house,
                       const std::vector<Viewpoint>& viewpoints, const std::vector<int>& floors,
                       const std::string& scan) {
    std::vector<cv::Mat> panels;
    const std::vector<int> order = levelOrder(house);  // floors[] counts levels from the lowest
    const std::vector<int> labels = meshTriangleFloors(mesh, house);
    for (size_t f = 0; f < order.size(); ++f) {
        const HouseLevel& level = house.levels[size_t(order[f])];
        const TriangleMesh floorMesh =
            selectTriangles(mesh, [&](size_t t) { return labels[t] == int(f); });
        const float top = float(level.boxMax.z()) + 0.5f;
        std::vector<LineSegment> edges;
        std::vector<Marker> markers;
        int count = 0;
        for (size_t a = 0; a < viewpoints.size(); ++a) {
            if (floors[a] != int(f) || !viewpoints[a].included) continue;
            ++count;
            Eigen::Vector3f pa = viewpoints[a].position().cast<float>();
            pa.z() = top;
            markers.push_back({pa, {0.1f, 0.3f, 0.9f}, 9.f, MarkerShape::Sphere});
            for (size_t b = a + 1; b < viewpoints.size(); ++b) {
                if (!viewpoints[a].unobstructed[b] || floors[b] != int(f)) continue;
                Eigen::Vector3f pb = viewpoints[b].position().cast<float>();
                pb.z() = top;
                edges.push_back({pa, pb, {0.2f, 0.45f, 1.f}});
            }
        }
        constexpr float kPxPerMetre = 40.f;
        cv::Mat plan = renderFloorPlan(floorMesh, edges, markers, level.boxMin.cast<float>(),
                                       level.boxMax.cast<float>(), kPxPerMetre);
        panels.push_back(withTitle(withPlanLegend(plan, kPxPerMetre),
                                   fmt::format("{} floor {}: {} viewpoints", scan, f, count)));
    }
    return sideBySide(panels, 8);
}

struct FloorCloud {
    std::vector<size_t> index;  ///< into the stored cloud
    std::vector<Eigen::Vector3f> positions;
    std::vector<uint16_t> embeddings;
    Eigen::Vector3f lo, hi;
};

/// The points of the lowest floor below ceiling height (so the view from above is open).
FloorCloud lowestFloorPoints(const StoredFeatureCloud& cloud, const House& house) {
    double floorZ = 0, ceilingZ = 2.1;
    if (!house.levels.empty()) {
        auto lowest =
            std::min_element(house.levels.begin(), house.levels.end(),
                             [](auto& a, auto& b) { return a.boxMin.z() < b.boxMin.z(); });
        floorZ = lowest->boxMin.z();
        ceilingZ = floorZ + 2.1;
    }
    FloorCloud out;
    out.lo = Eigen::Vector3f::Constant(1e9f);
    out.hi = -out.lo;
    const auto pos = cloud.positions();
    const auto emb = cloud.embeddings();
    const auto dim = size_t(cloud.dim());
    for (size_t i = 0; i < cloud.size(); ++i) {
        const Eigen::Vector3f p(pos[3 * i], pos[3 * i + 1], pos[3 * i + 2]);
        if (p.z() < floorZ - 0.3 || p.z() > ceilingZ) continue;
        out.index.push_back(i);
        out.positions.push_back(p);
        out.embeddings.insert(out.embeddings.end(), emb.begin() + long(i * dim),
                              emb.begin() + long((i + 1) * dim));
        out.lo = out.lo.cwiseMin(p);
        out.hi = out.hi.cwiseMax(p);
    }
    if (out.index.empty()) throw DataError(cloud.meta().encoder, "no points on the lowest floor");
    return out;
}

OrbitCamera overviewCamera(const FloorCloud& c) {
    OrbitCamera cam;
    cam.frame(c.lo, c.hi);
    cam.yaw = -1.1f;
    cam.pitch = 1.0f;
    cam.distance *= 0.85f;
    return cam;
}

/// Crosses at every instance of `category` on the floor, to check the heatmap against the truth.
std::vector<LineSegment> crossesAt(const House& house, const std::string& category) {
    std::vector<LineSegment> out;
    for (const HouseObject& o : house.objects) {
        if (categoryOf(house, o) != category) continue;
        const Eigen::Vector3f c =
            o.center.cast<float>() + Eigen::Vector3f(0, 0, float(o.radii.z()) + 0.05f);
        const float s = 0.25f;
        out.push_back({c - Eigen::Vector3f(s, 0, 0), c + Eigen::Vector3f(s, 0, 0), {1, 0, 0}});
        out.push_back({c - Eigen::Vector3f(0, s, 0), c + Eigen::Vector3f(0, s, 0), {1, 0, 0}});
        out.push_back({c, c + Eigen::Vector3f(0, 0, 2 * s), {1, 0, 0}});
    }
    return out;
}

/// The options of the one-scene figures (qualitative, UMAP).
QualitativeFigureOptions sceneFigureOptions(const FiguresOptions& o) {
    QualitativeFigureOptions q;
    q.data = o.data;
    q.model = o.model;
    q.base = o.base;
    q.outDir = o.out;
    q.split = o.split;
    q.scan = o.scan;
    q.encoder = o.encoder;
    q.radius = o.radius;
    q.seed = o.seed;
    return q;
}

/// The evaluation figures: the charts of --eval, the qualitative heatmap with --qualitative.
void runEval(const FiguresOptions& o) {
    fs::create_directories(o.out);
    std::vector<fs::path> written;
    if (!o.eval.empty()) written = writeEvalCharts(o.eval, o.out);
    if (o.qualitative) {
        if (o.data.empty()) throw UsageError("--qualitative needs --data");
        auto context = createContext("osmesa", 16, 16);
        written.push_back(writeQualitativeFigure(sceneFigureOptions(o)));
    }
    for (const auto& p : written) fmt::print("wrote {}\n", p.string());
}

void runSearchPaths(const FiguresOptions& o) {
    if (o.data.empty()) throw UsageError("--challenges needs --data");
    auto context = createContext("osmesa", 16, 16);
    SearchPathFigureOptions s;
    s.data = o.data;
    s.challenges = o.challenges;
    s.challenge = o.challenge;
    s.model = o.model;
    s.outDir = o.out;
    s.agents = o.agents;
    s.seed = o.seed;
    s.maxSteps = o.maxSteps;
    fmt::print("wrote {}\n", writeSearchPathFigure(s).string());
}

void run(const FiguresOptions& o) {
    declareInputTree(o.data, "the data folder");
    for (const fs::path& f : {o.eval, o.model, o.base, o.challenges}) declareInputFile(f);
    for (const fs::path& r : o.sensitivity) declareInputTree(r, "the run");
    for (const fs::path& log : o.loss) declareInputFile(log, "the training log");
    claimOutput(o.out, "--out");
    if (!o.loss.empty()) {
        fmt::print("wrote {}\n", writeLossCurveFigure(o.loss, o.out).string());
        return;
    }
    if (o.umap) {
        if (o.data.empty()) throw UsageError("--umap needs --data");
        fmt::print("wrote {}\n", writeUmapFigure(sceneFigureOptions(o)).string());
        return;
    }
    if (!o.sensitivity.empty()) {
        fmt::print("wrote {}\n", writeSensitivityFigure(o.sensitivity, o.out).string());
        return;
    }
    if (!o.challenges.empty()) return runSearchPaths(o);
    if (!o.eval.empty() || o.qualitative) return runEval(o);
    if (o.data.empty()) throw UsageError("figures: give --data (and/or --eval, --qualitative)");
    const DataFolder folder = openDataFolder(o.data);
    const std::string scan = o.scan.empty() ? folder.scans.front() : o.scan;
    requireScan(folder, scan);
    const House house = readHouseFile(houseFilePath(o.data, scan));
    const std::vector<Viewpoint> viewpoints = readConnectivity(connectivityPath(o.data, scan));
    const std::vector<int> floors = floorsFromHouse(viewpoints, house);
    auto context = createContext("osmesa", 16, 16);
    fs::create_directories(o.out);
    std::vector<fs::path> written;

    const fs::path overview = o.out / "building_overview.png";
    writePng(overview.string(),
             overviewFigure(buildingMesh(o.data, scan, house), house, viewpoints, floors, scan));
    written.push_back(overview);

    const fs::path featureFolder = featureDir(o.data, scan, o.encoder);
    if (fs::exists(featureFolder / "meta.json")) {
        const StoredFeatureCloud cloud(featureFolder);
        const FloorCloud fc = lowestFloorPoints(cloud, house);
        const OrbitCamera cam = overviewCamera(fc);
        CloudStyle pca;
        pca.colors = pcaColorsHalf(fitPcaHalf(fc.embeddings.data(), fc.index.size(), cloud.dim()),
                                   fc.embeddings.data(), fc.index.size(), cloud.dim());
        const fs::path pcaPath = o.out / "feature_pca.png";
        writePng(pcaPath.string(),
                 withTitle(renderCloud(fc.positions, pca, cam, o.width, o.height),
                           fmt::format("{} {}: {} points coloured by a 3-component PCA", scan,
                                       cloud.meta().encoder, fc.index.size())));
        written.push_back(pcaPath);

        const TextSide text(DataProfile(o.data), cloud.meta());
        CloudStyle heat;
        heat.scalars =
            cosineToQueryHalf(fc.embeddings.data(), fc.index.size(), text.embed(o.query));
        heat.lo = 0.f;
        heat.hi = 0.7f;
        cv::Mat image =
            renderCloud(fc.positions, heat, cam, o.width, o.height, crossesAt(house, o.query));
        cv::Mat framed(image.rows, image.cols + 110, CV_8UC3, cv::Scalar(255, 255, 255));
        image.copyTo(framed(cv::Rect(0, 0, image.cols, image.rows)));
        drawColorBar(framed, cv::Rect(image.cols + 12, 40, 24, image.rows - 80), heat.colormap,
                     heat.lo, heat.hi, 8, "cosine");
        const float best = *std::max_element(heat.scalars.begin(), heat.scalars.end());
        const fs::path heatPath = o.out / fmt::format("similarity_{}.png", o.query);
        writePng(heatPath.string(),
                 withTitle(framed, fmt::format("{}: cosine similarity to \"{}\" (max {:.2f}; red "
                                               "crosses: the annotated {}s)",
                                               scan, o.query, best, o.query)));
        written.push_back(heatPath);
    } else {
        fmt::print(stderr,
                   "no {} feature cloud for {}: run `proreff extract` for the cloud "
                   "figures\n",
                   o.encoder, scan);
    }
    for (const auto& p : written) fmt::print("wrote {}\n", p.string());
}

void setup(CLI::App& root) {
    auto o = std::make_shared<FiguresOptions>();
    auto* cmd = root.add_subcommand("figures", "Render the figures headlessly (OSMesa) to PNG");
    cmd->add_option("--data", o->data, "Data folder (required unless only --eval is given)");
    cmd->add_option("--out", o->out, "Output folder")->capture_default_str();
    cmd->add_option("--scan", o->scan, "Scan to show (default: the first of scans.txt)");
    cmd->add_option("--query", o->query, "Object name for the similarity heatmap")
        ->capture_default_str();
    addCloudChoice(*cmd, "--encoder", o->encoder, "Feature cloud to show, by role (default dino)")
        ->capture_default_str();
    addInt(*cmd, "--width", o->width, 16, 8192, "Cloud figure width")->capture_default_str();
    addInt(*cmd, "--height", o->height, 16, 8192, "Cloud figure height")->capture_default_str();
    cmd->add_option("--eval", o->eval,
                    "An eval-field report: draw eval_cosine_distributions.png and "
                    "eval_distance_bars.png (instead of the building figures)");
    cmd->add_flag("--qualitative", o->qualitative,
                  "Draw eval_qualitative.png for one val scene (needs --data and --model; "
                  "--base adds the base panel; instead of the building figures)");
    cmd->add_option("--model", o->model,
                    "Aligned model for --qualitative; the proreff agent's field for --challenges");
    cmd->add_option("--base", o->base, "Base model for --qualitative");
    addChoice(*cmd, "--split", o->split, splitChoices(),
              "Split of the qualitative scene (its first scan unless "
              "--scan)")
        ->capture_default_str();
    addReal(*cmd, "--radius", o->radius, 0, 1000, true, false,
            "Neighbourhood radius of the qualitative figure, m")
        ->capture_default_str();
    addSeed(*cmd, "--seed", o->seed,
            "Seed of the qualitative query choice; the run seed for --challenges")
        ->capture_default_str();
    cmd->add_option("--challenges", o->challenges,
                    "A challenge file: draw search_paths_<challenge>.png, the agents' paths, the "
                    "similarity heatmap and the cell scores (instead of the building figures)");
    cmd->add_option("--sensitivity", o->sensitivity,
                    "Run folders of `search` on worlds with other encoder knobs: SPL of every "
                    "agent against each knob (sensitivity.png)")
        ->expected(1, -1);
    cmd->add_flag("--umap", o->umap,
                  "Draw umap.png: ground truth vs base vs aligned predictions around one val "
                  "query on one UMAP (--model aligned and/or --base); without a model, "
                  "umap_<scan>.png, the map of the scan's feature cloud");
    cmd->add_option("--loss", o->loss,
                    "Training logs (M.log.jsonl of `train`): train and validation loss against "
                    "the triplets seen (loss_curves.png)")
        ->expected(1, -1);
    cmd->add_option("--challenge", o->challenge, "Challenge id (default: the file's first)");
    addChoice(*cmd, "--agents", o->agents, knownAgentNames(),
              "Agents of the path figure (comma-separated)")
        ->delimiter(',')
        ->capture_default_str();
    addInt(*cmd, "--max-steps", o->maxSteps, 1, 1000000, "Decisions per episode of the path figure")
        ->capture_default_str();
    cmd->callback([o] { run(*o); });
}

}  // namespace
PROREFF_VERB(figures, setup);
}  // namespace proreff::app
