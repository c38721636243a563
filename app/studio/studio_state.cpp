#include "app/studio/studio_state.h"

namespace proreff::app {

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
