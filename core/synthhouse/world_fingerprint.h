#pragma once
// Fingerprints that tie a trained field to the world and encoder it was trained on: a shipped
// field is only valid while the generator still builds the same houses and the stand-in encoder
// still maps categories to the same embeddings. Stored in the field file's metadata.
#include <cstdint>
#include <string>

#include "core/features/synth_encoder.h"

namespace proreff {

/// 16 hex digits over a preset's generated buildings (scan names, viewpoint ids and positions,
/// object categories and boxes, at 1 mm). Images are not rendered. Throws UsageError for an
/// unknown preset.
std::string worldFingerprint(const std::string& preset, uint64_t seed);

/// 16 hex digits over the text embeddings (at 1e-4) of every catalogue category under the encoder
/// createWorldEncoder(spec, 0, knobs) makes, its name, size and grid, and the knobs (at 1e-6:
/// noise and distractors change the image side only). Throws UsageError for an unknown spec.
std::string encoderFingerprint(const std::string& spec, const SynthEncoderKnobs& knobs = {});

}  // namespace proreff
