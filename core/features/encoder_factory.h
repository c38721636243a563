#pragma once
// Encoders by name: "synth-dino", "synth-clip", "torchscript:PATH". The TorchScript encoder lives
// in core/torch/ (LibTorch); it registers itself here so proreff_core never links LibTorch.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/features/encoder.h"
#include "core/features/synth_encoder.h"

namespace proreff {

struct EncoderOptions {
    int gridRows = 0;             ///< 0 (default): the encoder's own grid
    int gridCols = 0;             ///< 0 (default): the encoder's own grid
    CategoryRooms categoryRooms;  ///< prior for the synth encoders' text side; default empty
    /// The synth encoders' confusion knobs. Default: calibrated noise and prior, no distractors
    /// (a distractor rate needs distractorCategories).
    SynthEncoderKnobs knobs{1.0f, 1.0f, 0.0f};
    /// Categories the synth encoders' distractor patches resemble (needed when
    /// knobs.distractorRate > 0).
    std::vector<std::string> distractorCategories;
};

using TorchScriptFactory = std::function<std::unique_ptr<Encoder>(const std::string& path)>;

/// Sets (or, with an empty function, clears) the maker of "torchscript:PATH" encoders.
void registerTorchScriptFactory(TorchScriptFactory factory);

/// The role a cloud of this encoder fills (DESIGN.md section 2): "dino" for synth-dino, "clip"
/// for synth-clip; "" when the name does not say (a TorchScript spec).
std::string encoderRole(const std::string& encoder);

/// The spec forms createEncoder accepts: {"synth-dino", "synth-clip", "torchscript:PATH"}.
std::vector<std::string> knownEncoderSpecs();

/// Throws UsageError for an unknown spec (listing the known ones), a negative grid, a knob out of
/// range, a grid override on a TorchScript encoder, or "torchscript encoder not built" when no
/// TorchScript factory is registered.
std::unique_ptr<Encoder> createEncoder(const std::string& spec, const EncoderOptions& options = {});

}  // namespace proreff
