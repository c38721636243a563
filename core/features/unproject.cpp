#include "core/features/unproject.h"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>

#include "core/errors.h"
#include "core/features/patch_cells.h"

namespace proreff {

std::vector<PatchPoint> unprojectPatches(const cv::Mat& depthMetres, const CameraView& cam,
                                         int rows, int cols, const std::string& source) {
    if (depthMetres.empty() || depthMetres.type() != CV_32FC1)
        throw DataError(source, "expected a CV_32FC1 depth image in metres");
    const Intrinsics& k = cam.intrinsics;
    if (k.width != depthMetres.cols || k.height != depthMetres.rows)
        throw DataError(source, fmt::format("image is {}x{} but the intrinsics are for {}x{}",
                                            depthMetres.cols, depthMetres.rows, k.width, k.height));
    if (rows <= 0 || cols <= 0 || rows > depthMetres.rows || cols > depthMetres.cols)
        throw DataError(source, fmt::format("a {}x{} patch grid does not fit the {}x{} image", cols,
                                            rows, depthMetres.cols, depthMetres.rows));
    const CameraView grid{k.scaled(cols, rows), cam.camToWorld};
    std::vector<PatchPoint> points;
    points.reserve(size_t(rows) * cols);
    std::vector<float> valid;
    for (int r = 0; r < rows; ++r) {
        const auto [y0, y1] = cellRange(r, rows, depthMetres.rows);
        for (int c = 0; c < cols; ++c) {
            const auto [x0, x1] = cellRange(c, cols, depthMetres.cols);
            valid.clear();
            for (int y = y0; y < y1; ++y) {
                const float* row = depthMetres.ptr<float>(y);
                for (int x = x0; x < x1; ++x)
                    if (std::isfinite(row[x]) && row[x] > 0.f) valid.push_back(row[x]);
            }
            const size_t cell = size_t(y1 - y0) * size_t(x1 - x0);
            if (valid.empty() || double(valid.size()) < kMinValidDepthShare * double(cell))
                continue;
            const size_t mid = valid.size() / 2;
            std::nth_element(valid.begin(), valid.begin() + mid, valid.end());
            double depth = valid[mid];
            if (valid.size() % 2 == 0)
                depth = 0.5 * (depth + *std::max_element(valid.begin(), valid.begin() + mid));
            const Eigen::Vector3d p = unproject(grid, c + 0.5, r + 0.5, depth);
            points.push_back({r, c, p.cast<float>()});
        }
    }
    return points;
}

}  // namespace proreff
