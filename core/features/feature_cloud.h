#pragma once
// A feature point cloud: 3D points, each with the float16 embedding of the patch it came from and
// the viewpoint / camera that saw it. Arrays are parallel; embeddings are row-major n x dim.
#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/features/encoder.h"
#include "core/features/unproject.h"

namespace proreff {

struct FeatureCloud {
    int dim = 0;
    std::vector<Eigen::Vector3f> positions;
    std::vector<uint16_t> embeddings;  ///< float16, size() * dim
    std::vector<int32_t> viewpoint;    ///< viewpoint index per point
    std::vector<uint8_t> camera;       ///< camera (image) index within the viewpoint per point

    size_t size() const { return positions.size(); }
    /// Appends one point; `embedding` has dim floats (stored as float16).
    void append(const Eigen::Vector3f& position, const float* embedding, int32_t viewpointIndex,
                uint8_t cameraIndex);
    /// Embedding of point i as float32.
    Eigen::VectorXf embedding(size_t i) const;
    /// Throws DataError naming `source` when the arrays' sizes disagree with size() and dim.
    void checkConsistent(const std::string& source) const;
};

/// Appends the patches of `grid` at `points` (from unprojectPatches on the same grid). An empty
/// cloud with dim 0 takes the grid's dim. Throws DataError when the dims differ, a point lies
/// outside the grid, or camera is outside [0, 255].
void addImage(FeatureCloud& cloud, const PatchGrid& grid, const std::vector<PatchPoint>& points,
              int viewpoint, int camera);

}  // namespace proreff
