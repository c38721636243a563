#include "core/world/mesh_floors.h"

#include <map>

#include "core/world/floors.h"

namespace proreff {

std::vector<int> meshTriangleFloors(const TriangleMesh& mesh, const House& house) {
    const std::vector<int> order = levelOrder(house);
    std::map<int, int> floorOfLevel;
    for (size_t f = 0; f < order.size(); ++f)
        floorOfLevel[house.levels[size_t(order[f])].index] = int(f);
    std::vector<int> out(mesh.triangleCount(), -1);
    for (size_t t = 0; t < out.size(); ++t) {
        const uint32_t id = mesh.instances.empty() ? 0 : mesh.instances[mesh.indices[3 * t]];
        if (id == 0 || id > house.objects.size()) continue;
        const HouseObject& o = house.objects[id - 1];
        if (o.category >= 0 && house.categories[size_t(o.category)].name == "ceiling") {
            out[t] = kCeilingTriangle;
        } else if (o.region >= 0) {
            const auto it = floorOfLevel.find(house.regions[size_t(o.region)].level);
            if (it != floorOfLevel.end()) out[t] = it->second;
        }
    }
    return out;
}

TriangleMesh selectTriangles(const TriangleMesh& mesh, const std::function<bool(size_t)>& keep) {
    TriangleMesh out;
    for (size_t t = 0; t < mesh.triangleCount(); ++t) {
        if (!keep(t)) continue;
        for (int c = 0; c < 3; ++c) {
            const uint32_t v = mesh.indices[3 * t + size_t(c)];
            out.indices.push_back(uint32_t(out.positions.size()));
            out.positions.push_back(mesh.positions[v]);
            out.normals.push_back(mesh.normals[v]);
            out.colors.push_back(mesh.colors[v]);
            out.instances.push_back(mesh.instances.empty() ? 0 : mesh.instances[v]);
        }
    }
    return out;
}

}  // namespace proreff
