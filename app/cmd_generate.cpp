// proreff generate: SynthHouse buildings in the Matterport3D layout, images rendered headlessly.
#include <fmt/core.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "app/commands.h"
#include "app/option_checks.h"
#include "core/errors.h"
#include "core/io/file_bytes.h"
#include "core/io/output_policy.h"
#include "core/matterport/images.h"
#include "core/synthhouse/generate_building.h"
#include "core/synthhouse/presets.h"
#include "core/synthhouse/synth_writer.h"
#include "core/synthhouse/world_manifest.h"
#include "core/util/parallel.h"
#include "core/util/progress.h"
#include "core/world/data_folder.h"
#include "renderer/gl_context.h"
#include "renderer/scene_renderer.h"

namespace proreff::app {
namespace {

namespace fs = std::filesystem;

struct GenerateOptions {
    std::string preset = "default";
    fs::path out;
    uint64_t seed = 1;
    int width = 320, height = 256;
    std::string backend = "osmesa";
    bool images = true;
    SynthEncoderKnobs knobs;
    std::vector<std::string> splits;  ///< empty: every split
    bool force = false;
};

/// Refuses to replace a folder unless it is empty, or a data folder and --force says so.
void checkOutFolder(const GenerateOptions& o) {
    std::error_code ec;
    if (!fs::exists(o.out, ec)) return;
    if (!fs::is_directory(o.out, ec))
        throw UsageError("--out " + o.out.string() + " is a file; give a folder");
    if (fs::is_empty(o.out, ec)) return;
    if (!isDataFolder(o.out))
        throw UsageError("--out " + o.out.string() +
                         " holds files but no data folder (no scans.txt); refusing to replace it");
    if (!o.force)
        throw UsageError("--out " + o.out.string() +
                         " already holds a world; give --force to replace it whole (its feature "
                         "clouds go too), or choose another folder");
}

void renderImages(const fs::path& root, const SynthBuilding& b, const Intrinsics& k,
                  SceneRenderer& renderer, ProgressBar& bar) {
    renderer.upload(b.mesh);
    for (size_t v = 0; v < b.viewpoints.size(); ++v) {
        const std::vector<CameraView> rig = b.rig(v, k);
        std::vector<RigImages> shots;
        for (const CameraView& cam : rig) shots.push_back(renderer.render(cam));
        const std::string& pano = b.viewpoints[v].id;
        parallelFor(shots.size(), [&](size_t i) {
            const int cam = int(i / 6), yaw = int(i % 6);
            writeColorImage(colorImagePath(root, b.scan, pano, cam, yaw), shots[i].rgb);
            writeDepthImage(depthImagePath(root, b.scan, pano, cam, yaw), shots[i].depth);
            writeInstanceImage(instanceImagePath(root, b.scan, pano, cam, yaw), shots[i].instance);
        });
        bar.advance(shots.size());
    }
}

void run(const GenerateOptions& o) {
    o.knobs.validate();
    checkOutFolder(o);
    claimOutput(o.out, "--out");
    // Written whole into a staging folder beside it, then swapped into place: a kill or a full
    // disk keeps the previous world, and a replaced world keeps none of its old files.
    const fs::path staging = o.out.string() + ".partial";
    checkWriteTree(staging);
    std::error_code ec;
    fs::remove_all(staging, ec);
    std::vector<BuildingPlan> plans = presetPlan(o.preset, o.seed);
    if (!o.splits.empty()) {
        for (const std::string& s : o.splits)
            if (s != "train" && s != "val" && s != "test")
                throw UsageError("--splits: unknown split '" + s + "' (train, val, test)");
        std::erase_if(plans, [&](const BuildingPlan& p) {
            return std::find(o.splits.begin(), o.splits.end(), p.split) == o.splits.end();
        });
    }
    const Intrinsics k = synthIntrinsics(o.width, o.height);
    std::unique_ptr<GlContext> context;
    std::unique_ptr<SceneRenderer> renderer;
    if (o.images) {
        context = createContext(o.backend, 16, 16);
        renderer = std::make_unique<SceneRenderer>();
    }
    std::vector<ScanSplit> scans;
    nlohmann::ordered_json buildings = nlohmann::ordered_json::array();
    for (size_t i = 0; i < plans.size(); ++i) {
        const SynthBuilding b = generateBuilding(plans[i].spec, plans[i].seed);
        writeBuildingFiles(staging, b, k);
        if (o.images) {
            ProgressBar bar(fmt::format("{} {}/{} {}", o.preset, i + 1, plans.size(), b.scan),
                            b.viewpoints.size() * 18, "images");
            renderImages(staging, b, k, *renderer, bar);
        }
        scans.push_back({b.scan, plans[i].split});
        buildings.push_back({{"scan", b.scan},
                             {"split", plans[i].split},
                             {"seed", plans[i].seed},
                             {"viewpoints", b.viewpoints.size()},
                             {"floors", b.house.levels.size()},
                             {"objects", b.house.objects.size()}});
    }
    writeSplitLists(staging, scans);
    nlohmann::ordered_json meta{
        {"generator", "synthhouse"},
        {"preset", o.preset},
        {"seed", o.seed},
        {"image_size", {o.width, o.height}},
        {"images", o.images},
        {"encoder", nlohmann::ordered_json::parse(encoderKnobsJson(o.knobs))},
        {"buildings", buildings}};
    writeFileAtomic(staging / "synthhouse.json", meta.dump(1) + "\n");
    swapTreeIntoPlace(staging, o.out);
    fmt::print("wrote {} buildings ({} preset, seed {}) to {}\n", plans.size(), o.preset, o.seed,
               o.out.string());
}

void setup(CLI::App& root) {
    auto o = std::make_shared<GenerateOptions>();
    auto* cmd = root.add_subcommand(
        "generate", "Generate SynthHouse buildings in the Matterport3D layout (+ split lists)");
    addChoice(*cmd, "--preset", o->preset, presetNames(), "tiny | default | paper")
        ->capture_default_str();
    cmd->add_option("--out", o->out, "Output data folder")->required();
    addSeed(*cmd, "--seed", o->seed, "Random seed (same seed, same world)")->capture_default_str();
    addInt(*cmd, "--width", o->width, 16, 4096, "Rig image width in pixels")->capture_default_str();
    addInt(*cmd, "--height", o->height, 16, 4096, "Rig image height in pixels")
        ->capture_default_str();
    addChoice(*cmd, "--backend", o->backend, knownContextBackends(),
              "GL context: osmesa | glfw | auto")
        ->capture_default_str();
    cmd->add_flag("!--no-images", o->images, "Write only the graphs and annotations");
    cmd->add_flag("--force", o->force, "Replace an existing world in --out whole");
    addChoice(*cmd, "--splits", o->splits, splitChoices(),
              "Only the buildings of these splits (default: all)")
        ->delimiter(',');
    addReal(*cmd, "--encoder-noise", o->knobs.noiseScale, 0, 100, false, false,
            "World knob: scale of the stand-in encoders' per-patch noise (1 = calibrated)")
        ->capture_default_str();
    addReal(*cmd, "--prior-strength", o->knobs.priorStrength, 0, 100, false, false,
            "World knob: strength of the language prior's room context in text queries "
            "(1 = calibrated, 0 = none)")
        ->capture_default_str();
    addReal(*cmd, "--distractor-rate", o->knobs.distractorRate, 0, 1, false, false,
            "World knob: share of patches that resemble some target category")
        ->capture_default_str();
    cmd->callback([o] { run(*o); });
}

}  // namespace
PROREFF_VERB(generate, setup);
}  // namespace proreff::app
