#include "core/features/cloud_check.h"

#include <fmt/format.h>

#include <cmath>

#include "core/errors.h"
#include "core/io/half_rows.h"

namespace proreff {
namespace fs = std::filesystem;

void checkCloudContents(const fs::path& dir, const CloudArrays& c) {
    const size_t n = c.viewpoints.size();
    for (size_t i = 0; i < c.positions.size() / 3; ++i) {
        const float* p = c.positions.data() + 3 * i;
        if (!(std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2])))
            throw DataError(
                (dir / "positions.npy").string(),
                fmt::format("row {}: position ({}, {}, {}) is not finite", i, p[0], p[1], p[2]));
    }
    bool zero = false;
    const size_t rows = c.dim ? c.embeddings.size() / size_t(c.dim) : 0;
    const size_t bad = firstBadHalfRow(c.embeddings.data(), rows, size_t(c.dim), &zero);
    if (bad < n)
        throw DataError((dir / "embeddings.npy").string(),
                        zero ? fmt::format("row {}: the embedding is all zeros (embeddings are "
                                           "unit vectors)",
                                           bad)
                             : fmt::format("row {}: the embedding holds NaN or infinity", bad));
    for (size_t i = 0; i < n; ++i)
        if (c.viewpoints[i] < 0 || c.viewpoints[i] >= c.viewpointCount)
            throw DataError((dir / "viewpoint.npy").string(),
                            fmt::format("row {}: viewpoint index {} outside the {} viewpoints of "
                                        "meta.json",
                                        i, c.viewpoints[i], c.viewpointCount));
    for (size_t i = 0; i < c.cameras.size(); ++i)
        if (c.cameras[i] >= kRigImages)
            throw DataError((dir / "camera.npy").string(),
                            fmt::format("row {}: camera {} outside the rig's {} images", i,
                                        int(c.cameras[i]), kRigImages));
}

}  // namespace proreff
