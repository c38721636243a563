// proreff extract: feature point clouds for every viewpoint of a data folder.
#include <fmt/core.h>

#include <filesystem>

#include "app/commands.h"
#include "app/option_checks.h"
#include "core/data/data_profile.h"
#include "core/errors.h"
#include "core/features/encoder_role.h"
#include "core/features/extract_scan.h"
#include "core/features/feature_store.h"
#include "core/io/file_lock.h"
#include "core/io/output_policy.h"
#include "core/matterport/images.h"
#include "core/synthhouse/world_manifest.h"
#include "core/util/progress.h"
#include "core/world/connectivity.h"
#include "core/world/data_folder.h"

namespace proreff::app {
namespace {

namespace fs = std::filesystem;

struct ExtractOptions {
    fs::path data;
    std::vector<std::string> encoders{kDinoRole, kClipRole};
    int grid = 0;
    std::vector<std::string> scans;
    int threads = 0;
    bool force = false;
};

/// True when the scan already has a complete cloud of this role from this encoder (same
/// fingerprint: weights, grid, knobs) over the scan's current viewpoints, newer than its camera
/// parameters and the world manifest (whose encoder knobs it was made with).
bool upToDate(const fs::path& data, const std::string& scan, const std::string& role,
              const Encoder& encoder) {
    const fs::path dir = featureDir(data, scan, role);
    recoverCutSwap(dir);
    if (!fs::exists(dir / "meta.json")) return false;
    try {
        const StoredFeatureCloud stored(dir);
        std::vector<std::string> ids;
        for (const Viewpoint& v : readConnectivity(connectivityPath(data, scan)))
            ids.push_back(v.id);
        const FeatureMeta& m = stored.meta();
        const bool same = m.encoderFingerprint.empty()  // a cloud from before fingerprints
                              ? m.encoder == encoder.name() && isStandInEncoder(m.encoder)
                              : m.encoderFingerprint == encoder.fingerprint();
        return same && m.role == role && m.encoder == encoder.name() &&
               stored.dim() == encoder.dim() && m.gridRows == encoder.gridRows() &&
               m.gridCols == encoder.gridCols() && m.viewpoints == ids &&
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
    std::vector<EncoderChoice> choices;
    for (const std::string& arg : o.encoders) {
        choices.push_back(parseEncoderChoice(arg));
        for (size_t i = 0; i + 1 < choices.size(); ++i)
            if (choices[i].role == choices.back().role)
                throw UsageError("--encoder: two encoders for the " + choices.back().role +
                                 " role");
    }
    const DataProfile profile(o.data);
    const bool synthetic = profile.kind() == DataKind::Synthetic;
    for (const EncoderChoice& choice : choices) {
        const auto encoder = profile.encoder(choice.spec, o.grid);
        if (encoder->readsInstances() && !synthetic)
            throw UsageError(fmt::format(
                "{} is a SynthHouse stand-in (it reads instance images) and {} is not SynthHouse "
                "data: give this role a real encoder, e.g. --encoder {}=torchscript:MODULE.pt",
                encoder->name(), o.data.string(), choice.role));
        std::vector<std::string> todo;
        size_t images = 0;
        for (const std::string& scan : scans) {
            if (!o.force && upToDate(o.data, scan, choice.role, *encoder)) continue;
            todo.push_back(scan);
            images += countScanImages(o.data, scan);
        }
        const std::string label = choice.role + " (" + encoder->name() + ")";
        if (todo.empty()) {
            fmt::print("{}: all {} scans up to date (--force re-extracts)\n", label, scans.size());
            continue;
        }
        ProgressBar bar(fmt::format("extract {} {}x{}x{}", label, encoder->gridRows(),
                                    encoder->gridCols(), encoder->dim()),
                        images, "images");
        size_t points = 0;
        for (const std::string& scan : todo) {
            const fs::path dir = roleFeatureDir(o.data, scan, choice.role);
            const FileLock lock(dir.string() + ".lock", dir.string(), "another proreff extract");
            points += extractScan(
                          o.data, scan, *encoder, [&] { bar.advance(); }, o.threads, choice.role)
                          .points;
        }
        bar.finish();
        fmt::print("{}: {} scans, {} points, {:.2f} GB of float16 embeddings\n", label, todo.size(),
                   points, points * encoder->dim() * 2 / 1e9);
    }
}

void setup(CLI::App& root) {
    auto o = std::make_shared<ExtractOptions>();
    auto* cmd = root.add_subcommand("extract", "Feature point clouds for every viewpoint");
    cmd->add_option("--data", o->data, "Data folder (Matterport3D layout)")->required();
    addChoice(*cmd, "--encoder", o->encoders, encoderChoices(),
              "ROLE=ENCODER, ROLE dino or clip, ENCODER synth-dino | synth-clip | "
              "torchscript:PATH; a bare dino / clip / synth-dino / synth-clip names the "
              "stand-in (repeatable; default: both stand-ins, on SynthHouse data)");
    addInt(*cmd, "--grid", o->grid, 0, 1024,
           "Patch grid side (0 = the encoder's default; a TorchScript module's input is the "
           "grid times its patch size)");
    cmd->add_option("--scans", o->scans, "Only these scans")->delimiter(',');
    addInt(*cmd, "--threads", o->threads, 0, kMaxThreads, "Worker threads (0 = all cores)");
    cmd->add_flag("--force", o->force, "Re-extract scans that are up to date");
    cmd->callback([o] { run(*o); });
}

}  // namespace
PROREFF_VERB(extract, setup);
}  // namespace proreff::app
