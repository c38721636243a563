#pragma once
// Where an episode succeeds on arrival: a goal viewpoint, or one whose 360-degree spin passes the
// similarity stop test (the best point of its observation in the stop encoder's cloud above
// tau_stop). The simulator applies the test; challenges keep their starts outside the region and
// record its share of the building.
#include <span>
#include <string>
#include <vector>

#include "core/search/search_world.h"

namespace proreff {

/// The best similarity to the target among the points of `node`'s observation in `encoder`'s
/// cloud (`similarity`: world.similarities(encoder, target)); -inf for an empty observation.
float observationBest(const SearchWorld& world, const std::string& encoder,
                      std::span<const float> similarity, int node);

/// Per node: 1 when it is one of `goals` or its spin passes the stop test for `target`.
/// Throws UsageError when the world has no `encoder` cloud.
std::vector<char> successRegion(const SearchWorld& world, const std::string& target,
                                const std::vector<int>& goals, const std::string& encoder,
                                double tauStop);

}  // namespace proreff
