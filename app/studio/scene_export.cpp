#include "app/studio/scene_export.h"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>

#include "core/errors.h"
#include "core/search/floor_grounds.h"

namespace proreff::app {

std::unique_ptr<CellScoreMap> buildCellScoreMap(const SceneData& data, const AgentParams& params) {
    if (!data.hasCloud()) throw UsageError("no feature cloud loaded: no cells to score");
    const StoredFeatureCloud& cloud = *data.cloud;
    std::vector<double> cameraZ;
    std::vector<int> floors;
    for (size_t v = 0; v < data.viewpoints.size(); ++v) {
        if (!data.viewpoints[v].included) continue;
        cameraZ.push_back(data.viewpoints[v].position().z());
        floors.push_back(data.floors[v]);
    }
    try {
        return std::make_unique<CellScoreMap>(
            cloud.positions().data(), cloud.embeddings().data(), cloud.size(), cloud.dim(),
            floorGrounds(cameraZ, floors, params.cameraHeight), params);
    } catch (const UsageError& e) {  // a bad point of the cloud: a data problem
        throw DataError(featureDir(data.folder.root, data.scan, data.encoder).string(),
                        std::string("cells: ") + e.what());
    }
}

std::string cellScalarName(double radius) {
    std::string s = fmt::format("cell_d_r{:.1f}", radius);
    std::replace(s.begin(), s.end(), '.', '_');
    return s;
}

CloudExport sceneCloudExport(const SceneData& data, const std::vector<uint8_t>& visible,
                             const std::vector<Eigen::Vector3f>& rgb,
                             const std::vector<CloudScalar>& scalars) {
    if (!data.hasCloud()) throw UsageError("no feature cloud loaded: nothing to export");
    const size_t n = data.positions.size();
    const auto sized = [&](size_t got, const std::string& what) {
        if (got != n)
            throw UsageError(
                fmt::format("cloud export: {} has {} values for {} points", what, got, n));
    };
    if (!visible.empty()) sized(visible.size(), "the visibility mask");
    if (!rgb.empty()) sized(rgb.size(), "the colours");
    for (const CloudScalar& s : scalars) sized(s.values.size(), "scalar '" + s.name + "'");

    CloudExport out;
    out.scalars.push_back({"height", {}});
    out.scalars.push_back({"floor", {}});
    for (const CloudScalar& s : scalars) out.scalars.push_back({s.name, {}});
    for (size_t i = 0; i < n; ++i) {
        if (!visible.empty() && !visible[i]) continue;
        const Eigen::Vector3f& p = data.positions[i];
        out.positions.push_back({p.x(), p.y(), p.z()});
        if (!rgb.empty()) {
            const auto byte = [](float c) {
                return uint8_t(std::lround(std::clamp(c, 0.f, 1.f) * 255.f));
            };
            out.colors.push_back({byte(rgb[i].x()), byte(rgb[i].y()), byte(rgb[i].z())});
        }
        out.scalars[0].values.push_back(p.z());
        out.scalars[1].values.push_back(i < data.pointFloor.size() ? float(data.pointFloor[i])
                                                                   : NAN);
        for (size_t k = 0; k < scalars.size(); ++k)
            out.scalars[2 + k].values.push_back(scalars[k].values[i]);
    }
    return out;
}

}  // namespace proreff::app
