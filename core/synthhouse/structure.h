#pragma once
// The fixed geometry of a SynthHouse building: walls with door openings (one wall object per
// room side, on that room's side of the wall line), floor and ceiling slabs per room (with the
// stair openings cut out), door frames, the steps of every stair flight and the railings around
// the stair openings. Every piece is a scene object with its category.
#include "core/synthhouse/scene.h"
#include "core/util/rng.h"

namespace proreff {

/// Adds the structure objects to `scene` and sets every room's floorObject.
void buildStructure(Scene& scene, Rng& rng);

/// Index of the stairwell room on a level, -1 when there is none.
int stairRoomOn(const Scene& scene, int level);

}  // namespace proreff
