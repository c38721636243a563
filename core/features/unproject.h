#pragma once
// Depth image -> one 3D point per patch of a grid: the positions of a feature point cloud.
#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "core/geometry/camera.h"

namespace proreff {

struct PatchPoint {
    int row = 0, col = 0;
    Eigen::Vector3f position = Eigen::Vector3f::Zero();  ///< world frame, metres
};

/// Minimum share of valid (finite, > 0) depth pixels for a cell to give a point. 0.5.
constexpr double kMinValidDepthShare = 0.5;

/// One point per patch-grid cell (cells as in patch_cells.h) that has at least
/// kMinValidDepthShare valid pixels: the median of the cell's valid depths, unprojected at the
/// cell centre (col + 0.5, row + 0.5) with cam.intrinsics scaled to the cols x rows grid.
/// `depthMetres` is CV_32FC1 axial depth in metres (0, negative or non-finite = no reading).
/// Points come in row-major order. Throws DataError naming `source` when the image type is
/// wrong, the intrinsics' size differs from the image's, or the grid is empty or larger than
/// the image.
std::vector<PatchPoint> unprojectPatches(const cv::Mat& depthMetres, const CameraView& cam,
                                         int rows, int cols,
                                         const std::string& source = "depth image");

}  // namespace proreff
