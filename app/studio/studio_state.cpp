#include "app/studio/studio_state.h"

namespace proreff::app {

namespace {
constexpr ColorMode kModes[] = {ColorMode::Rgb,        ColorMode::Pca,        ColorMode::Height,
                                ColorMode::Similarity, ColorMode::Prediction, ColorMode::Cells};
}

const char* colorModeName(ColorMode mode) {
    switch (mode) {
        case ColorMode::Rgb:
            return "rgb";
        case ColorMode::Pca:
            return "pca";
        case ColorMode::Height:
            return "height";
        case ColorMode::Similarity:
            return "similarity";
        case ColorMode::Prediction:
            return "prediction";
        case ColorMode::Cells:
            return "cells";
    }
    return "?";
}

std::vector<std::string> colorModeNames() {
    std::vector<std::string> out;
    for (ColorMode m : kModes) out.push_back(colorModeName(m));
    return out;
}

std::optional<ColorMode> parseColorMode(const std::string& name) {
    for (ColorMode m : kModes)
        if (name == colorModeName(m)) return m;
    return std::nullopt;
}

bool* layerByName(Layers& l, const std::string& name) {
    if (name == "mesh") return &l.mesh;
    if (name == "points") return &l.points;
    if (name == "graph") return &l.graph;
    if (name == "cells") return &l.cells;
    if (name == "objects") return &l.objects;
    if (name == "labels") return &l.labels;
    return nullptr;
}

std::vector<std::string> layerNames() {
    return {"mesh", "points", "graph", "cells", "objects", "labels"};
}

}  // namespace proreff::app
