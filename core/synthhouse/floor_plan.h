#pragma once
// The floor plan of a SynthHouse building: per level a hallway between two bands of typed rooms
// (Matterport region codes, real-home sizes), doors and archways joining them, and for
// multi-floor buildings a stairwell at the same place on every level whose flights alternate
// direction (a switch-back stair) and whose landings join the floors.
#include "core/synthhouse/building_spec.h"
#include "core/synthhouse/scene.h"
#include "core/util/rng.h"

namespace proreff {

/// Rooms, doors, stair flights, floor holes and landings of a new building (no objects yet).
/// Every room of a level is reachable from every other through doors; throws UsageError for an
/// invalid spec.
Scene layoutBuilding(const BuildingSpec& spec, Rng& rng);

/// Width and depth of the stairwell (two lanes of steps plus a landing at each end).
Eigen::Vector2d stairwellSize(double levelHeight);

}  // namespace proreff
