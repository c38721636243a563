#pragma once
// Small objects placed by the catalogue's co-occurrence rules: each rule fires with its
// probability per support in a matching room and puts its objects exactly on top of a support
// surface (or on the floor), near its anchor object when it has one. A few objects per floor
// then go to unusual rooms.
#include "core/synthhouse/scene.h"
#include "core/util/rng.h"

namespace proreff {

/// Adds the small objects to a furnished scene.
void placeSmallObjects(Scene& scene, Rng& rng);

}  // namespace proreff
