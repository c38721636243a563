#pragma once
// The sensitivity figure of `proreff figures --sensitivity RUNS...`: SPL of every agent against
// each world knob (encoder noise, language-prior strength, distractor rate), one panel per knob
// that the runs vary while the other knobs sit at their defaults. Each run folder of
// `proreff search` holds its world's knobs in run.json ("encoder_knobs") and Table I in
// table.json.
#include <filesystem>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "core/features/synth_encoder.h"

namespace proreff::app {

struct SensitivityRun {
    std::filesystem::path folder;
    SynthEncoderKnobs knobs;
    std::vector<std::pair<std::string, double>> spl;  ///< (agent label, SPL in [0, 1]), table order
};

/// Reads run.json and table.json of a run folder. Throws DataError naming the file when one is
/// missing or malformed (a run.json without "encoder_knobs" reads as the default knobs).
SensitivityRun readSensitivityRun(const std::filesystem::path& folder);

/// One panel (SPL in percent against the knob) per knob with at least two values among the runs
/// whose other knobs are at their defaults, side by side. Throws UsageError when no knob varies.
cv::Mat sensitivityFigure(const std::vector<SensitivityRun>& runs);

/// Reads the runs, writes sensitivity.png into outDir and returns its path.
std::filesystem::path writeSensitivityFigure(const std::vector<std::filesystem::path>& runs,
                                             const std::filesystem::path& outDir);

}  // namespace proreff::app
