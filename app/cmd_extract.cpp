// proreff extract: feature point clouds for every viewpoint of a data folder.
#include <fmt/core.h>

#include <filesystem>

#include "app/commands.h"
#include "app/option_checks.h"
#include "core/errors.h"
#include "core/features/extract_scan.h"
#include "core/features/feature_store.h"
#include "core/io/file_lock.h"
#include "core/io/output_policy.h"
#include "core/matterport/images.h"
#include "core/synthhouse/synth_encoders.h"
#include "core/synthhouse/world_manifest.h"
#include "core/util/progress.h"
#include "core/world/connectivity.h"
#include "core/world/data_folder.h"

namespace proreff::app {
namespace {

namespace fs = std::filesystem;

struct ExtractOptions {
    fs::path data;
    std::vector<std::string> encoders{"synth-dino", "synth-clip"};
    int grid = 0;
    std::vector<std::string> scans;
    int threads = 0;
    bool force = false;
};

/// True when the scan already has a complete cloud from this encoder at this grid, over the
/// scan's current viewpoints, newer than its camera parameters and the world manifest (whose
/// encoder knobs it was made with).
bool upToDate(const fs::path& data, const std::string& scan, const std::string& spec,
              const Encoder& encoder) {
    const fs::path dir = featureDir(data, scan, encoder.name());
    recoverCutSwap(dir);
    if (!fs::exists(dir / "meta.json")) return false;
    try {
        const StoredFeatureCloud stored(dir);
        std::vector<std::string> ids;
        for (const Viewpoint& v : readConnectivity(connectivityPath(data, scan)))
            ids.push_back(v.id);
        return stored.meta().encoder == encoder.name() && spec.rfind("torchscript:", 0) != 0 &&
               stored.dim() == encoder.dim() && stored.meta().gridRows == encoder.gridRows() &&
               stored.meta().gridCols == encoder.gridCols() && stored.meta().viewpoints == ids &&
               fs::last_write_time(dir / "meta.json") >=
                   fs::last_write_time(cameraConfPath(data, scan)) &&
               (!fs::exists(worldManifestPath(data)) ||
                fs::last_write_time(dir / "meta.json") >=
                    fs::last_write_time(worldManifestPath(data)));
    } catch (const DataError&) {
        return false;
    }
}

void run(const ExtractOptions& o) {
    const DataFolder folder = openDataFolder(o.data);
    const std::vector<std::string> scans = o.scans.empty() ? folder.scans : o.scans;
    for (const std::string& scan : scans) {
        requireScan(folder, scan);
        declareOwnedOutput(o.data / scan / "features");
    }
    for (const std::string& spec : o.encoders) {
        const auto encoder = createDataEncoder(o.data, spec, o.grid);
        std::vector<std::string> todo;
        size_t images = 0;
        for (const std::string& scan : scans) {
            if (!o.force && upToDate(o.data, scan, spec, *encoder)) continue;
            todo.push_back(scan);
            images += countScanImages(o.data, scan);
        }
        if (todo.empty()) {
            fmt::print("{}: all {} scans up to date (--force re-extracts)\n", encoder->name(),
                       scans.size());
            continue;
        }
        ProgressBar bar(fmt::format("extract {} {}x{}x{}", encoder->name(), encoder->gridRows(),
                                    encoder->gridCols(), encoder->dim()),
                        images, "images");
        size_t points = 0;
        for (const std::string& scan : todo) {
            const fs::path dir = featureDir(o.data, scan, encoder->name());
            const FileLock lock(dir.string() + ".lock", dir.string(), "another proreff extract");
            points += extractScan(
                          o.data, scan, *encoder, [&] { bar.advance(); }, o.threads)
                          .points;
        }
        bar.finish();
        fmt::print("{}: {} scans, {} points, {:.2f} GB of float16 embeddings\n", encoder->name(),
                   todo.size(), points, points * encoder->dim() * 2 / 1e9);
    }
}

void setup(CLI::App& root) {
    auto o = std::make_shared<ExtractOptions>();
    auto* cmd = root.add_subcommand("extract", "Feature point clouds for every viewpoint");
    cmd->add_option("--data", o->data, "Data folder (Matterport3D layout)")->required();
    addChoice(*cmd, "--encoder", o->encoders, encoderChoices(),
              "synth-dino | synth-clip | torchscript:PATH (repeatable; default: both "
              "stand-ins)");
    addInt(*cmd, "--grid", o->grid, 0, 1024, "Patch grid side (0 = the encoder's default)");
    cmd->add_option("--scans", o->scans, "Only these scans")->delimiter(',');
    addInt(*cmd, "--threads", o->threads, 0, kMaxThreads, "Worker threads (0 = all cores)");
    cmd->add_flag("--force", o->force, "Re-extract scans that are up to date");
    cmd->callback([o] { run(*o); });
}

}  // namespace
PROREFF_VERB(extract, setup);
}  // namespace proreff::app
