#pragma once
// generateBuilding: a seeded SynthHouse building (layout, structure, furniture, small objects,
// viewpoint graph) as House + TriangleMesh + viewpoints. The same spec and seed always give the
// identical building.
#include <cstdint>
#include <string>

#include "core/synthhouse/building_spec.h"
#include "core/synthhouse/synth_building.h"

namespace proreff {

/// Throws UsageError for an invalid spec.
SynthBuilding generateBuilding(const BuildingSpec& spec, uint64_t seed);

/// The 11-character scan name [A-Za-z0-9] of a seed.
std::string synthScanName(uint64_t seed);

}  // namespace proreff
