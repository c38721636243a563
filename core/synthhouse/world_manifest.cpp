#include "core/synthhouse/world_manifest.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "core/errors.h"
#include "core/io/file_bytes.h"

namespace proreff {

std::filesystem::path worldManifestPath(const std::filesystem::path& data) {
    return data / "synthhouse.json";
}

std::optional<WorldManifest> readWorldManifest(const std::filesystem::path& data) {
    const auto path = worldManifestPath(data);
    if (!std::filesystem::exists(path)) return std::nullopt;
    try {
        const auto j = nlohmann::json::parse(readFileBytes(path));
        WorldManifest m{j.at("preset").get<std::string>(), j.at("seed").get<uint64_t>(), {}};
        if (j.contains("encoder")) {
            const auto& e = j.at("encoder");
            m.encoder.noiseScale = e.value("noise_scale", m.encoder.noiseScale);
            m.encoder.priorStrength = e.value("prior_strength", m.encoder.priorStrength);
            m.encoder.distractorRate = e.value("distractor_rate", m.encoder.distractorRate);
        }
        m.encoder.validate();
        return m;
    } catch (const nlohmann::json::exception& e) {
        throw DataError(path.string(), std::string("malformed: ") + e.what());
    } catch (const UsageError& e) {
        throw DataError(path.string(), e.what());
    }
}

std::string encoderKnobsJson(const SynthEncoderKnobs& knobs) {
    const auto exact = [](float v) { return std::round(double(v) * 1e6) / 1e6; };  // no 0.004000001
    const nlohmann::ordered_json j{{"noise_scale", exact(knobs.noiseScale)},
                                   {"prior_strength", exact(knobs.priorStrength)},
                                   {"distractor_rate", exact(knobs.distractorRate)}};
    return j.dump();
}

}  // namespace proreff
