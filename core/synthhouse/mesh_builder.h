#pragma once
// The renderable mesh of a scene: every part as a box or cylinder in its colour, with the
// instance id = object index + 1.
#include "core/geometry/mesh.h"
#include "core/synthhouse/scene.h"

namespace proreff {

TriangleMesh buildMesh(const Scene& scene);

}  // namespace proreff
