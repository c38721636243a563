#pragma once
// Furniture for every room by its type: placed along walls (backs against the wall), with the
// usual arrangements (chairs around the dining table, coffee table before the sofa and the TV
// opposite, nightstands beside the bed, the chair at the desk, stove and fridge in the counter
// run), never blocking doors, and always leaving the room's doors joined by free floor.
#include "core/synthhouse/scene.h"
#include "core/util/rng.h"

namespace proreff {

/// Adds furniture objects for every room (rooms' floorObject must be set).
void furnishRooms(Scene& scene, Rng& rng);

/// Keep-out zones of a room's doors: the opening (widened) and the floor just inside it.
std::vector<Rect> doorZones(const Scene& scene, int room, double depth = 0.9);

/// True when, with `footprints` blocked (grown by the robot radius), every door of the room is
/// reachable from every other through free floor and at least `minFreeShare` of the floor is
/// reachable.
bool roomStaysOpen(const Scene& scene, int room, const std::vector<Rect>& footprints,
                   double minFreeShare = 0.3);

}  // namespace proreff
