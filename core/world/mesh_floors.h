#pragma once
// A building mesh split by floor: which floor each triangle belongs to (through the .house
// object its instance id names) and the sub-mesh of chosen triangles. The studio (floor filter)
// and the overview figure (one plan per floor) both cut the mesh this way.
#include <functional>
#include <vector>

#include "core/geometry/mesh.h"
#include "core/matterport/house.h"

namespace proreff {

/// The label of a triangle of a ceiling object (drawn from above, ceilings hide the rooms).
constexpr int kCeilingTriangle = -2;

/// Per triangle of `mesh` (instance id = index into house.objects + 1; 0: no object): the floor
/// (0 = the lowest level, as levelOrder in core/world/floors.h) of its object's region;
/// kCeilingTriangle for a ceiling object; -1 for no object, an object without a region or a
/// region of an unknown level.
std::vector<int> meshTriangleFloors(const TriangleMesh& mesh, const House& house);

/// The triangles t of `mesh` with keep(t), their vertices copied (normals, colours, instances).
TriangleMesh selectTriangles(const TriangleMesh& mesh, const std::function<bool(size_t)>& keep);

}  // namespace proreff
