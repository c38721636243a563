// proreff export-cloud: one scan's feature cloud as a PCD or PLY file (through PCL's io) for
// pcl_viewer, CloudCompare and the like, with its image colours and the studio's scalars: height
// and floor, the similarity to a text query or a picked point, each field's prediction around the
// picked point, and the ProReFF cells' Wasserstein D per level for the text query.
#include <fmt/core.h>

#include <filesystem>

#include "app/commands.h"
#include "app/field_fit.h"
#include "app/option_checks.h"
#include "app/studio/scene_export.h"
#include "core/data/text_side.h"
#include "core/errors.h"
#include "core/features/encoder_role.h"
#include "core/features/point_image_colors.h"
#include "core/features/similarity.h"
#include "core/field/prediction_heatmap.h"
#include "core/io/output_policy.h"

namespace proreff::app {
namespace {

namespace fs = std::filesystem;

struct Options {
    fs::path data, out, model, base;
    std::string scan, encoder = kDinoRole, query;
    long long pick = -1;
    float radius = 3.f;
    bool ascii = false, noColor = false, allowForeignField = false;
};

void run(const Options& o) {
    declareInputTree(o.data, "the data folder");
    declareInputFile(o.model, "the model");
    declareInputFile(o.base, "the base model");
    claimOutput(o.out, "--out");
    if (o.pick >= 0 && !o.query.empty()) throw UsageError("give --query or --pick, not both");
    if (!o.query.empty() && o.model.empty() && !o.base.empty())
        throw UsageError("the cells' D needs --model (the aligned field)");
    const DataFolder folder = openDataFolder(o.data);
    const std::string scan = o.scan.empty() ? folder.scans.front() : o.scan;
    SceneData data;
    loadScan(data, o.data, scan, o.encoder);
    if (!data.hasCloud() || data.encoder != o.encoder)
        throw UsageError(
            fmt::format("{} has no {} feature cloud (proreff extract makes it)", scan, o.encoder));
    const StoredFeatureCloud& cloud = *data.cloud;
    std::vector<std::pair<std::string, LoadedField>> fields;
    for (const fs::path& file : {o.model, o.base}) {
        if (file.empty()) continue;
        LoadedField f = loadField(file, cloud.dim(), "the feature cloud");
        checkFieldFits(f.info, file, o.data, o.allowForeignField);
        std::string name = f.info.align ? "aligned" : "base";
        if (!fields.empty() && fields.front().first == name) name += "_2";  // two of a kind
        fields.emplace_back(std::move(name), std::move(f));
    }

    std::vector<CloudScalar> scalars;
    if (!o.query.empty()) {
        const Eigen::VectorXf q = TextSide(DataProfile(o.data), cloud.meta()).embed(o.query);
        scalars.push_back(
            {"similarity", cosineToQueryHalf(cloud.embeddings().data(), cloud.size(), q)});
        if (!fields.empty()) {
            const AgentParams params;
            const auto map = buildCellScoreMap(data, params);
            const CellLevelScores cells = map->score(fields.front().second.field, q);
            for (size_t l = 0; l < cells.points.size(); ++l)
                scalars.push_back({cellScalarName(cells.radii[l]), cells.points[l]});
        }
    } else if (o.pick >= 0) {
        if (size_t(o.pick) >= cloud.size())
            throw UsageError(
                fmt::format("--pick {}: the cloud has {} points", o.pick, cloud.size()));
        Eigen::VectorXf q(cloud.dim());
        cloud.embedding(size_t(o.pick), q.data());
        scalars.push_back(
            {"similarity", cosineToQueryHalf(cloud.embeddings().data(), cloud.size(), q)});
        for (const auto& [name, f] : fields)
            scalars.push_back(
                {"prediction_" + name,
                 predictionAgreement(f.field, q, data.positions[size_t(o.pick)], data.positions,
                                     cloud.embeddings().data(), o.radius)});
    }
    std::vector<Eigen::Vector3f> rgb;
    if (!o.noColor) rgb = pointColorsFromImages(o.data, scan, cloud);
    const CloudExport out = sceneCloudExport(data, {}, rgb, scalars);
    writeCloudFile(o.out, out, o.ascii);
    std::string names = "height, floor";
    for (const CloudScalar& s : scalars) names += ", " + s.name;
    fmt::print("{} points of {} ({}{}) -> {}\n", out.positions.size(), scan,
               rgb.empty() ? "" : "rgb, ", names, o.out.string());
}

void setup(CLI::App& root) {
    auto o = std::make_shared<Options>();
    auto* cmd = root.add_subcommand(
        "export-cloud",
        "A scan's feature cloud as a PCD or PLY file (PCL's io) with colours and scalars");
    cmd->add_option("--data", o->data, "Data folder")->required();
    cmd->add_option("--out", o->out, "Cloud file: .pcd or .ply (binary unless --ascii)")
        ->required();
    cmd->add_option("--scan", o->scan, "Scan (default: the folder's first)");
    addCloudChoice(*cmd, "--encoder", o->encoder, "Feature cloud, by role (default dino)")
        ->capture_default_str();
    cmd->add_option("--query", o->query,
                    "Text query: a similarity scalar and, with --model, the cells' D per level");
    addInt(*cmd, "--pick", o->pick, 0, 1000000000000LL,
           "Point index whose embedding is the query: similarity and, with fields, "
           "each field's prediction within --radius");
    cmd->add_option("--model", o->model, "Trained field (the aligned one for the cells' D)");
    cmd->add_option("--base", o->base, "A second field (predictions with --pick)");
    addReal(*cmd, "--radius", o->radius, 0, 1000, true, false,
            "Prediction radius around the pick, m")
        ->capture_default_str();
    cmd->add_flag("--ascii", o->ascii, "Write ASCII instead of binary");
    cmd->add_flag("--no-color", o->noColor, "Leave out the colours (no colour images needed)");
    cmd->add_flag("--allow-foreign-field", o->allowForeignField,
                  "Use fields trained on another world or encoder (warns; refused otherwise)");
    cmd->callback([o] { run(*o); });
}

}  // namespace
PROREFF_VERB(export_cloud, setup);
}  // namespace proreff::app
