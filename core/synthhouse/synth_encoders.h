#pragma once
// The encoders of a SynthHouse world: the stand-ins get the language prior of
// core/features/language_prior.h (their own idea of where things are, not the generator's
// placement rules), the catalogue's target categories as what distractor patches resemble, and
// the world's confusion knobs. A data folder's encoders come from DataProfile::encoder
// (core/data/data_profile.h), which makes them here with the folder's knobs, so image and text
// sides always agree.
#include <filesystem>
#include <memory>
#include <string>

#include "core/features/encoder.h"
#include "core/features/synth_encoder.h"

namespace proreff {

/// spec: "synth-dino" | "synth-clip" | "torchscript:PATH". grid 0 = the encoder's default.
/// knobs apply to the stand-ins only. Throws UsageError for an unknown spec (listing the known
/// ones) or a knob out of range.
std::unique_ptr<Encoder> createWorldEncoder(const std::string& spec, int grid = 0,
                                            const SynthEncoderKnobs& knobs = {});

/// The knobs of DATA/synthhouse.json; the defaults for a folder without one (real data).
/// Throws DataError naming the manifest when it is malformed.
SynthEncoderKnobs worldEncoderKnobs(const std::filesystem::path& data);

}  // namespace proreff
