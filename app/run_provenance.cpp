#include "app/run_provenance.h"

#include <fmt/core.h>

#include <nlohmann/json.hpp>

#include "core/errors.h"
#include "core/features/cloud_fingerprint.h"
#include "core/features/feature_store.h"
#include "core/features/synth_random.h"
#include "core/io/file_bytes.h"
#include "core/synthhouse/world_manifest.h"
#include "core/world/data_folder.h"

namespace proreff::app {

namespace fs = std::filesystem;

std::string challengeHash(std::string_view fileBytes) {
    return fmt::format("{:016x}", synth::hashString(fileBytes));
}

nlohmann::json dataFingerprints(const fs::path& data, const std::vector<std::string>& scans,
                                const std::vector<std::string>& encoders) {
    uint64_t world = synth::hashString(readFileBytes(scanListPath(data)));
    if (fs::exists(worldManifestPath(data)))
        world = synth::hashString(readFileBytes(worldManifestPath(data)), world);
    nlohmann::json clouds = nlohmann::json::object(), filled = nlohmann::json::object();
    for (const std::string& scan : scans) {
        world = synth::hashString(readFileBytes(connectivityPath(data, scan)), world);
        for (const std::string& encoder : encoders) {
            const fs::path dir = featureDir(data, scan, encoder);
            clouds[scan + "/" + encoder] = cloudFingerprint(dir);
            if (filled.contains(encoder)) continue;
            const FeatureMeta m = readFeatureMeta(dir / "meta.json");
            filled[encoder] = {
                {"encoder", m.encoder}, {"fingerprint", m.encoderFingerprint}, {"dim", m.dim}};
        }
    }
    return {{"world", fmt::format("{:016x}", world)}, {"clouds", clouds}, {"encoders", filled}};
}

fs::path exportRunFile(const fs::path& episodes) {
    fs::path p = episodes;
    p += ".run.json";
    return p;
}

namespace {

std::optional<std::string> hashIn(const fs::path& runJson) {
    if (!fs::exists(runJson)) return std::nullopt;
    nlohmann::json j;
    try {
        j = nlohmann::json::parse(readFileBytes(runJson));
    } catch (const nlohmann::json::exception& e) {
        throw DataError(runJson.string(), std::string("not valid JSON: ") + e.what());
    }
    const auto it = j.find("challenges_hash");
    if (it == j.end()) return std::nullopt;
    if (!it->is_string()) throw DataError(runJson.string(), "\"challenges_hash\" is not a string");
    return it->get<std::string>();
}

}  // namespace

std::vector<RecordedHash> recordedChallengeHashes(const std::vector<fs::path>& episodeFiles) {
    std::vector<RecordedHash> out;
    for (const fs::path& f : episodeFiles) {
        for (const fs::path& runJson : {exportRunFile(f), f.parent_path() / "run.json"}) {
            if (auto h = hashIn(runJson)) {
                out.push_back({runJson, *h});
                break;
            }
        }
    }
    return out;
}

}  // namespace proreff::app
