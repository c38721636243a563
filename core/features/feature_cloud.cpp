#include "core/features/feature_cloud.h"

#include <fmt/format.h>

#include "core/errors.h"
#include "core/io/float16.h"

namespace proreff {

namespace {
constexpr const char* kCloud = "feature cloud";
}

void FeatureCloud::append(const Eigen::Vector3f& position, const float* embedding,
                          int32_t viewpointIndex, uint8_t cameraIndex) {
    const size_t at = embeddings.size();
    embeddings.resize(at + size_t(dim));
    floatsToHalves(embedding, embeddings.data() + at, size_t(dim));
    positions.push_back(position);
    viewpoint.push_back(viewpointIndex);
    camera.push_back(cameraIndex);
}

Eigen::VectorXf FeatureCloud::embedding(size_t i) const {
    Eigen::VectorXf v(dim);
    halvesToFloats(embeddings.data() + i * size_t(dim), v.data(), size_t(dim));
    return v;
}

void FeatureCloud::checkConsistent(const std::string& source) const {
    const size_t n = size();
    if (dim <= 0 && n > 0) throw DataError(source, "points without an embedding dimension");
    if (embeddings.size() != n * size_t(dim) || viewpoint.size() != n || camera.size() != n)
        throw DataError(source,
                        fmt::format("{} positions but {} embedding values (dim {}), {} "
                                    "viewpoint and {} camera entries",
                                    n, embeddings.size(), dim, viewpoint.size(), camera.size()));
}

void addImage(FeatureCloud& cloud, const PatchGrid& grid, const std::vector<PatchPoint>& points,
              int viewpoint, int camera) {
    if (cloud.dim == 0 && cloud.size() == 0) cloud.dim = grid.dim;
    if (grid.dim != cloud.dim)
        throw DataError(kCloud, fmt::format("patch dim {} does not match the cloud's dim {}",
                                            grid.dim, cloud.dim));
    if (grid.data.size() != size_t(grid.rows) * grid.cols * grid.dim)
        throw DataError(kCloud, "patch grid data does not match its rows x cols x dim");
    if (camera < 0 || camera > 255)
        throw DataError(kCloud, fmt::format("camera index {} outside 0-255", camera));
    for (const PatchPoint& p : points)
        if (p.row < 0 || p.row >= grid.rows || p.col < 0 || p.col >= grid.cols)
            throw DataError(kCloud, fmt::format("point at patch ({}, {}) outside the {}x{} grid",
                                                p.row, p.col, grid.rows, grid.cols));
    for (const PatchPoint& p : points)
        cloud.append(p.position, grid.patch(p.row, p.col), viewpoint, uint8_t(camera));
}

}  // namespace proreff
