#include "app/studio/scene_data.h"

#include <fmt/core.h>

#include <algorithm>
#include <map>

#include "core/errors.h"
#include "core/features/encoder_role.h"
#include "core/synthhouse/building_mesh.h"
#include "core/world/building.h"
#include "core/world/floors.h"
#include "core/world/mesh_floors.h"

namespace proreff::app {

namespace fs = std::filesystem;

int SceneData::viewpointIndex(const std::string& id) const {
    for (size_t i = 0; i < viewpoints.size(); ++i)
        if (viewpoints[i].id == id) return int(i);
    return -1;
}

namespace {

std::vector<float> medianFloorHeights(const std::vector<Viewpoint>& vps,
                                      const std::vector<int>& floors) {
    std::vector<std::vector<float>> heights(size_t(floorCount(floors)));
    for (size_t i = 0; i < vps.size(); ++i)
        heights[size_t(floors[i])].push_back(float(vps[i].position().z() - vps[i].height));
    std::vector<float> out;
    for (auto& h : heights) {
        if (h.empty()) {
            out.push_back(out.empty() ? 0.f : out.back() + 3.f);
            continue;
        }
        std::nth_element(h.begin(), h.begin() + long(h.size() / 2), h.end());
        out.push_back(h[h.size() / 2]);
    }
    return out;
}

/// Drops ceiling triangles (they hide the rooms from above) and labels the others by floor.
void splitMesh(SceneData& d, const TriangleMesh& full) {
    const std::vector<int> labels = meshTriangleFloors(full, d.house);
    const auto notCeiling = [&](size_t t) { return labels[t] != kCeilingTriangle; };
    d.mesh = selectTriangles(full, notCeiling);
    d.meshTriangleFloor.clear();
    for (size_t t = 0; t < labels.size(); ++t)
        if (notCeiling(t)) d.meshTriangleFloor.push_back(labels[t]);
}

/// The roles whose clouds the scan has (core/features/feature_store.h featureDir).
std::vector<std::string> presentEncoders(const fs::path& root, const std::string& scan) {
    std::vector<std::string> out;
    std::error_code ec;
    for (const std::string& role : encoderRoles())
        if (fs::exists(featureDir(root, scan, role) / "meta.json", ec)) out.push_back(role);
    return out;
}

}  // namespace

void loadScan(SceneData& d, const fs::path& root, const std::string& scan,
              const std::string& encoder) {
    SceneData n;
    n.folder = openDataFolder(root);
    n.scan = scan.empty() ? n.folder.scans.front() : scan;
    Building building = loadBuilding(root, n.scan);
    n.viewpoints = std::move(building.viewpoints);
    n.house = std::move(building.house);
    n.floors = std::move(building.floors);
    n.floorBase = medianFloorHeights(n.viewpoints, n.floors);
    splitMesh(n, buildingMesh(root, n.scan, n.house));
    n.encoders = presentEncoders(root, n.scan);
    if (!n.encoders.empty()) {
        const std::string role = roleOf(encoder);
        const bool wanted =
            std::find(n.encoders.begin(), n.encoders.end(), role) != n.encoders.end();
        loadCloud(n, wanted ? role : n.encoders.front());
    }
    d = std::move(n);
}

void loadCloud(SceneData& d, const std::string& name) {
    const std::string role = roleOf(name);
    const std::string& encoder = role.empty() ? name : role;
    if (std::find(d.encoders.begin(), d.encoders.end(), encoder) == d.encoders.end()) {
        std::string known;
        for (const auto& e : d.encoders) known += (known.empty() ? "" : ", ") + e;
        throw UsageError(fmt::format("scan {} has no {} feature cloud (it has: {})", d.scan,
                                     encoder, known.empty() ? "none; run proreff extract" : known));
    }
    auto cloud = std::make_unique<StoredFeatureCloud>(featureDir(d.folder.root, d.scan, encoder));
    std::map<std::string, int> floorOf;
    for (size_t i = 0; i < d.viewpoints.size(); ++i) floorOf[d.viewpoints[i].id] = d.floors[i];
    std::vector<int> metaFloor;
    for (const auto& id : cloud->meta().viewpoints) {
        const auto it = floorOf.find(id);
        metaFloor.push_back(it == floorOf.end() ? 0 : it->second);
    }
    const auto pos = cloud->positions();
    const auto vp = cloud->viewpoints();
    d.positions.resize(cloud->size());
    d.pointFloor.resize(cloud->size());
    for (size_t i = 0; i < cloud->size(); ++i) {
        d.positions[i] = {pos[3 * i], pos[3 * i + 1], pos[3 * i + 2]};
        d.pointFloor[i] = metaFloor[size_t(vp[i])];
    }
    d.cloud = std::move(cloud);
    d.encoder = encoder;
}

TriangleMesh floorMesh(const SceneData& d, int floor) {
    if (floor < 0) return d.mesh;
    return selectTriangles(d.mesh, [&](size_t t) { return d.meshTriangleFloor[t] == floor; });
}

}  // namespace proreff::app
