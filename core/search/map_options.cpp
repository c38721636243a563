#include "core/search/map_options.h"

#include <utility>

namespace proreff {

SemanticMapOptions semanticMapOptions(const AgentParams& params, std::vector<double> floorHeights) {
    SemanticMapOptions o;
    o.voxel = params.voxel;
    o.cellSize = params.cellSize;
    o.visitRadius = params.visitRadius;
    o.cellVisitedShare = params.cellVisitedShare;
    o.floorSlack = params.floorSlack;
    o.floorHeights = std::move(floorHeights);
    o.threads = params.threads;
    return o;
}

}  // namespace proreff
