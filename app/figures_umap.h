#pragma once
// The UMAP figure of `proreff figures --umap` (core/eval/umap_scene.h): with --model (aligned)
// and/or --base, one panel per set (ground truth, base, aligned) on one shared map, every
// panel's own points coloured by its clusters over the others in grey, the K centroids circled;
// without a model, the map of a sample of the scan's feature cloud. Drawn with OpenCV (no GL).
#include <cstdint>
#include <filesystem>
#include <string>

namespace proreff::app {

struct UmapFigureOptions {
    std::filesystem::path data, model, base, outDir;
    std::string split = "val", scan, encoder = "synth-dino";  ///< scan: default the split's first
    float radius = 3.f;
    uint64_t seed = 0;
    int threads = 2;
};

/// umap.png (with fields) or umap_<scan>.png (the cloud's map) in outDir; returns the path.
/// Throws DataError naming the file for a missing model, cloud or split.
std::filesystem::path writeUmapFigure(const UmapFigureOptions& options);

}  // namespace proreff::app
