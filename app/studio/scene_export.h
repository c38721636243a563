#pragma once
// What a loaded scene exports as a PCD / PLY cloud (core/pcl/cloud_file.h), shared by the
// studio's "Export cloud" and `proreff export-cloud`: the cloud's points (the shown ones), their
// image colours and every scalar computed for them, and the cell map both score cells with.
#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "app/studio/scene_data.h"
#include "core/pcl/cloud_file.h"
#include "core/search/agent_params.h"
#include "core/search/cell_score_map.h"

namespace proreff::app {

/// The cell map of the scene's loaded cloud over its floors (the planner's cells). Throws
/// DataError naming the cloud folder for a bad point, UsageError without a cloud.
std::unique_ptr<CellScoreMap> buildCellScoreMap(const SceneData& data, const AgentParams& params);

/// Field name of level `radius`'s cell scores: "cell_d_r0_1" for 0.1 m.
std::string cellScalarName(double radius);

/// The points whose `visible` byte is set (all when `visible` is empty), with `rgb` (values in
/// [0, 1], one a point, or empty: no colour field) and the scalars "height" (z, m) and "floor",
/// then `scalars` (one value a cloud point each; NaN where undefined). Throws UsageError
/// without a cloud or when a size differs from the cloud's.
CloudExport sceneCloudExport(const SceneData& data, const std::vector<uint8_t>& visible,
                             const std::vector<Eigen::Vector3f>& rgb,
                             const std::vector<CloudScalar>& scalars);

}  // namespace proreff::app
