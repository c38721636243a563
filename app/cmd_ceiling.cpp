// proreff ceiling: the empirical ceiling's table (core/field/ceiling_table.h): what a perfect
// field trained on a split's buildings would predict for each target category at each level's
// radius, measured from their DINO clouds (core/search/shell_samples.h). `search --agents
// proreff-empirical --empirical FILE` reads it.
#include <fmt/core.h>

#include <filesystem>

#include "app/commands.h"
#include "app/option_checks.h"
#include "core/errors.h"
#include "core/features/encoder_role.h"
#include "core/field/ceiling_table.h"
#include "core/io/output_policy.h"
#include "core/search/agent_params.h"
#include "core/search/proreff_planner.h"
#include "core/search/search_world.h"
#include "core/search/shell_samples.h"
#include "core/synthhouse/world_manifest.h"
#include "core/util/progress.h"
#include "core/world/data_folder.h"

namespace proreff::app {
namespace {

namespace fs = std::filesystem;

struct Options {
    fs::path data, out;
    std::string split = "train";
    std::string encoder = kDinoRole;
    AgentParams params;  ///< radii, K and the K-means caps, as search takes them
    ShellOptions shells;
};

void run(Options o) {
    declareInputTree(o.data, "the data folder");
    claimOutput(o.out, "--out");
    requireAscending("--radii", o.params.radii);
    const DataFolder folder = openDataFolder(o.data);
    const auto split = folder.splits.find(o.split);
    if (split == folder.splits.end() || split->second.empty())
        throw DataError(splitListPath(o.data, o.split).string(), "lists no building");
    o.shells.radii = o.params.radii;
    SearchWorldOptions worldOptions;
    worldOptions.encoders = {o.encoder};
    worldOptions.goals = false;
    std::optional<ShellSampler> sampler;
    ProgressBar bar("ceiling", split->second.size(), "buildings");
    for (const std::string& scan : split->second) {
        const SearchWorld world(o.data, scan, worldOptions);
        if (!sampler) sampler.emplace(world.cloud(o.encoder).dim(), o.shells);
        sampler->addWorld(world, o.encoder);
        world.dropResidentPages();
        bar.advance(1, scan);
    }
    bar.finish();

    CeilingTable table;
    table.radii = o.params.radii;
    table.dim = sampler->dim();
    table.clusters = o.params.clusters;
    table.shellWidth = o.shells.shellWidth;
    table.encoder = o.encoder;
    const auto manifest = readWorldManifest(o.data);
    table.source = fmt::format("{} {} ({} buildings)",
                               manifest ? manifest->name() : o.data.filename().string(), o.split,
                               split->second.size());
    const KMeansOptions kmeans = clusterOptions(o.params, o.params.seed, o.params.threads);
    for (const std::string& category : sampler->categories()) {
        std::vector<ClusterSummary> levels;
        std::vector<size_t> pairs;
        for (size_t l = 0; l < table.radii.size(); ++l) {
            if (sampler->pairs(category, l) < size_t(kmeans.k)) break;
            levels.push_back(sampler->summary(category, l, kmeans));
            pairs.push_back(sampler->pairs(category, l));
        }
        if (levels.size() != table.radii.size()) {
            fmt::print(stderr,
                       "warning: '{}' has fewer than K = {} pairs at some level: left out\n",
                       category, kmeans.k);
            continue;
        }
        fmt::print("{:<16} {:>7} target points, pairs per level:", category,
                   sampler->targetPoints(category));
        for (size_t p : pairs) fmt::print(" {}", p);
        fmt::print("\n");
        table.levels[category] = std::move(levels);
        table.pairs[category] = std::move(pairs);
    }
    if (table.levels.empty())
        throw DataError(o.data.string(),
                        "no target category has points inside its boxes in "
                        "split '" +
                            o.split + "'");
    writeCeilingTable(o.out, table);
    fmt::print("{} categories, {} levels, K = {}, from {} -> {}\n", table.levels.size(),
               table.radii.size(), table.clusters, table.source, o.out.string());
}

void setup(CLI::App& root) {
    auto o = std::make_shared<Options>();
    auto* cmd = root.add_subcommand(
        "ceiling",
        "The empirical ceiling's table: what a perfect field trained on a split "
        "predicts per target category and level");
    cmd->add_option("--data", o->data, "Data folder (Matterport3D layout) with DINO clouds")
        ->required();
    addChoice(*cmd, "--split", o->split, splitChoices(), "Split whose buildings it is measured on")
        ->capture_default_str();
    cmd->add_option("--out", o->out, "Table file (.safetensors)")->required();
    addCloudChoice(*cmd, "--encoder", o->encoder, "The cloud it is measured on, by role")
        ->capture_default_str();
    addReal(*cmd, "--radii", o->params.radii, 0, 1000, true, false,
            "Level radii, m (those search runs with)")
        ->delimiter(',')
        ->capture_default_str();
    addInt(*cmd, "--clusters", o->params.clusters, 1, 100000, "K of each level's summary")
        ->capture_default_str();
    addReal(*cmd, "--shell-width", o->shells.shellWidth, 0, 1, false, true,
            "Relative half-width w of a level's shell [r(1-w), r(1+w)]")
        ->capture_default_str();
    addReal(*cmd, "--box-margin", o->shells.boxMargin, 0, 10, false, false,
            "Metres around an object box still counting as the object")
        ->capture_default_str();
    addInt(*cmd, "--target-points", o->shells.targetPoints, 1, 1000000,
           "Target points sampled per observation and category")
        ->capture_default_str();
    addInt(*cmd, "--sample-cap", o->shells.sampleCap, 1, 100000000,
           "Embeddings kept per category and level")
        ->capture_default_str();
    addSeed(*cmd, "--seed", o->params.seed, "Seed of the samples and of K-means")
        ->capture_default_str();
    cmd->callback([o] {
        Options options = *o;
        options.shells.seed = options.params.seed;
        run(std::move(options));
    });
}

}  // namespace
PROREFF_VERB(ceiling, setup);
}  // namespace proreff::app
