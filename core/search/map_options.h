#pragma once
// The semantic map's options as the agents' parameters set them.
#include <vector>

#include "core/search/agent_params.h"
#include "core/search/semantic_map.h"

namespace proreff {

/// voxel, cellSize, visitRadius, cellVisitedShare, floorSlack and threads from `params`, with the
/// given floor grounds (ascending; empty: cube cells).
SemanticMapOptions semanticMapOptions(const AgentParams& params,
                                      std::vector<double> floorHeights = {});

}  // namespace proreff
