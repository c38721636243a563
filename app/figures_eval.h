#pragma once
// The evaluation figures of `proreff figures`: the charts of an eval-field report and the
// qualitative heatmap of one val scene (rendered through the current GL context).
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/features/encoder_role.h"

namespace proreff::app {

/// eval_cosine_distributions.png and eval_distance_bars.png in `outDir` from the report's
/// histograms and distance statistics; returns the files written. Throws DataError naming the
/// report when it is unreadable or holds neither result.
std::vector<std::filesystem::path> writeEvalCharts(const std::filesystem::path& report,
                                                   const std::filesystem::path& outDir);

struct QualitativeFigureOptions {
    std::filesystem::path data, model, base, outDir;
    std::string split = "val", scan, encoder = kDinoRole;  ///< scan: default the split's first
    float radius = 3.f;
    uint64_t seed = 0;
    int panelWidth = 640, panelHeight = 480;
    int threads = 2;
};

/// eval_qualitative.png: true similarity, predicted-vs-true similarity of base and of aligned,
/// and the scene after the alignment rotation, each titled, with a colour bar. Needs a current
/// GL context. Throws DataError naming the file for a missing model, cloud or split.
std::filesystem::path writeQualitativeFigure(const QualitativeFigureOptions& options);

}  // namespace proreff::app
