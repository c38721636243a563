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

/// Makes a "torchscript:PATH" encoder with a grid x grid patch grid (0: the module's default).
using TorchScriptFactory =
    std::function<std::unique_ptr<Encoder>(const std::string& path, int grid)>;

/// Sets (or, with an empty function, clears) the maker of "torchscript:PATH" encoders.
void registerTorchScriptFactory(TorchScriptFactory factory);

/// The spec forms createEncoder accepts: {"synth-dino", "synth-clip", "torchscript:PATH"}.
std::vector<std::string> knownEncoderSpecs();

/// Throws UsageError for an unknown spec (listing the known ones), a negative grid, a knob out of
/// range, a non-square grid for a TorchScript encoder, or "torchscript encoder not built" when no
/// TorchScript factory is registered.
std::unique_ptr<Encoder> createEncoder(const std::string& spec, const EncoderOptions& options = {});

}  // namespace proreff
