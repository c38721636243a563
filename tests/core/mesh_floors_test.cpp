// The mesh split by floor (core/world/mesh_floors.h) on a hand-made two-level house: each
// triangle takes its object's level (the lower level is floor 0 whatever its index), ceilings and
// objects without a level are told apart, and the selected sub-mesh keeps the vertex attributes.
#include <gtest/gtest.h>

#include "core/world/mesh_floors.h"

using namespace proreff;

namespace {

House twoLevelHouse() {
    House h;
    HouseLevel upper, lower;
    upper.index = 0;  // listed first, but higher
    upper.boxMin = {0, 0, 3};
    upper.boxMax = {10, 10, 6};
    upper.position = {5, 5, 4.5};
    lower.index = 1;
    lower.boxMin = {0, 0, 0};
    lower.boxMax = {10, 10, 3};
    lower.position = {5, 5, 1.5};
    h.levels = {upper, lower};
    HouseRegion r0, r1;
    r0.index = 0, r0.level = 0;
    r1.index = 1, r1.level = 1;
    h.regions = {r0, r1};
    HouseCategory bed, ceiling;
    bed.index = 0, bed.name = "bed";
    ceiling.index = 1, ceiling.name = "ceiling";
    h.categories = {bed, ceiling};
    HouseObject a, b, c, d;
    a.region = 1, a.category = 0;   // a bed downstairs
    b.region = 0, b.category = 0;   // a bed upstairs
    c.region = 1, c.category = 1;   // a ceiling
    d.region = -1, d.category = 0;  // an object without a region
    h.objects = {a, b, c, d};
    return h;
}

}  // namespace

TEST(MeshFloors, TrianglesTakeTheirObjectsFloorAndSelectionKeepsAttributes) {
    const House house = twoLevelHouse();
    TriangleMesh mesh;
    for (uint32_t id = 0; id <= 4; ++id)  // 12 triangles a box; id 0: no object
        mesh.addBox({float(id), 0, 1}, {0.5f, 0.5f, 0.5f}, 0.f, {0.1f * float(id), 0.5f, 0.5f}, id);
    const std::vector<int> labels = meshTriangleFloors(mesh, house);
    ASSERT_EQ(labels.size(), mesh.triangleCount());
    const int expected[] = {-1, 0, 1, kCeilingTriangle, -1};
    for (size_t t = 0; t < labels.size(); ++t)
        EXPECT_EQ(labels[t], expected[t / 12]) << "triangle " << t;

    const TriangleMesh upstairs = selectTriangles(mesh, [&](size_t t) { return labels[t] == 1; });
    ASSERT_EQ(upstairs.triangleCount(), 12u);
    for (size_t v = 0; v < upstairs.vertexCount(); ++v) {
        EXPECT_EQ(upstairs.instances[v], 2u);
        EXPECT_FLOAT_EQ(upstairs.colors[v].x(), 0.2f);
        EXPECT_NEAR(upstairs.positions[v].x(), 2.f, 0.5f + 1e-5f) << "the box of object 2";
    }
    EXPECT_EQ(selectTriangles(mesh, [](size_t) { return false; }).triangleCount(), 0u);
    EXPECT_EQ(selectTriangles(mesh, [](size_t) { return true; }).vertexCount(),
              3 * mesh.triangleCount());
}
