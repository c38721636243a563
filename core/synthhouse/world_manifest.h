#pragma once
// DATA/synthhouse.json: which SynthHouse preset and seed made a data folder (written by
// `proreff generate`), so the world can be rebuilt exactly (meshes for figures, fingerprints), and
// the stand-in encoders' confusion knobs of the world:
//   "encoder": {"noise_scale": 1, "prior_strength": 1, "distractor_rate": 0.004}
// (absent: the defaults of SynthEncoderKnobs).
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "core/features/synth_encoder.h"

namespace proreff {

struct WorldManifest {
    std::string preset;
    uint64_t seed = 0;
    SynthEncoderKnobs encoder;
    /// "synthhouse:<preset>:<seed>"
    std::string name() const { return "synthhouse:" + preset + ":" + std::to_string(seed); }
};

std::filesystem::path worldManifestPath(const std::filesystem::path& data);

/// The manifest of a SynthHouse data folder; nullopt when the folder has none (real data).
/// Throws DataError naming the file when it exists but is malformed or a knob is out of range.
std::optional<WorldManifest> readWorldManifest(const std::filesystem::path& data);

/// The "encoder" object of the manifest, as JSON text.
std::string encoderKnobsJson(const SynthEncoderKnobs& knobs);

}  // namespace proreff
