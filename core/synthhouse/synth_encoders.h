#pragma once
// The encoders of a SynthHouse world: the stand-ins get the catalogue's category -> room prior, so
// the text embedding of "kettle" carries kitchen context. Every caller (extract, figures, agents)
// creates encoders here, so image and text sides always agree.
#include <memory>
#include <string>

#include "core/features/encoder.h"

namespace proreff {

/// spec: "synth-dino" | "synth-clip" | "torchscript:PATH". grid 0 = the encoder's default.
/// Throws UsageError for an unknown spec (listing the known ones).
std::unique_ptr<Encoder> createWorldEncoder(const std::string& spec, int grid = 0);

}  // namespace proreff
