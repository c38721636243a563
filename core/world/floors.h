#pragma once
// Which floor each viewpoint stands on. Floor height of a viewpoint: z_floor = position.z - height.
#include <vector>

#include "core/matterport/house.h"
#include "core/world/viewpoint.h"

namespace proreff {

struct FloorOptions {
    /// Two floor heights within this distance are density neighbours. Default 0.15 m.
    double neighbourRadius = 0.15;
    /// A floor needs at least max(minViewpoints, minFraction * included) dense viewpoints.
    /// Defaults 3 and 0.03.
    int minViewpoints = 3;
    double minFraction = 0.03;
    /// Floors whose median heights are closer than this are one floor (split levels). Default 1.5
    /// m.
    double mergeDistance = 1.5;
};

/// Floor index per viewpoint (file order; 0 = lowest), clustering the floor heights of the
/// included viewpoints in 1D: dense viewpoints (many others at the same floor height) chain into
/// floors, floors closer than mergeDistance merge, and every viewpoint (sparse stair ones,
/// excluded ones) joins the nearest floor. A building with no dense group is one floor.
/// Empty input gives an empty result.
std::vector<int> inferFloors(const std::vector<Viewpoint>& viewpoints,
                             const FloorOptions& options = {});

/// Indices into house.levels from the lowest level up (by box bottom, then position z): floor k
/// of floorsFromHouse is house.levels[levelOrder(house)[k]].
std::vector<int> levelOrder(const House& house);

/// Floor index per viewpoint from the house's levels: the index (into the levels sorted by the
/// bottom of their box, then by position z) of the level whose z range contains the viewpoint's
/// floor height (the one with the closest bottom if several do), else the nearest level.
/// Falls back to inferFloors() when the house has no levels.
std::vector<int> floorsFromHouse(const std::vector<Viewpoint>& viewpoints, const House& house);

/// Number of floors that `floors` uses (max + 1; 0 when empty).
int floorCount(const std::vector<int>& floors);

}  // namespace proreff
