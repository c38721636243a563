#pragma once
// The UMAP figure of `proreff figures --umap` (core/eval/umap_scene.h): with --model (aligned)
// and/or --base, one panel per set (ground truth, base, aligned) on one shared map, every
// panel's own points coloured by its clusters over the others in grey, the K centroids circled;
// without a model, the map of a sample of the scan's feature cloud. Drawn with OpenCV (no GL).
#include <filesystem>

#include "app/figures_eval.h"

namespace proreff::app {

/// The scene figures' options (data, model, base, outDir, split, scan, encoder, radius, seed).
using UmapFigureOptions = QualitativeFigureOptions;

/// umap.png (with fields) or umap_<scan>.png (the cloud's map) in outDir; returns the path.
/// Throws DataError naming the file for a missing model, cloud or split.
std::filesystem::path writeUmapFigure(const UmapFigureOptions& options);

}  // namespace proreff::app
