#pragma once
// Principal components of embeddings, for "colour by a PCA of the features" views.
#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace proreff {

struct PcaBasis {
    Eigen::VectorXf mean;        ///< dim
    Eigen::MatrixXf components;  ///< dim x k, unit columns, by decreasing variance
    Eigen::VectorXf variance;    ///< k
};

/// Fits k components to `n` float16 embeddings of width `dim` (row-major), using at most
/// `maxSamples` of them drawn with `seed`. Throws std::invalid_argument when n == 0 or k > dim.
PcaBasis fitPcaHalf(const uint16_t* embeddings, size_t n, int dim, int k = 3,
                    size_t maxSamples = 20000, uint64_t seed = 1);

/// RGB in [0, 1] per embedding: the first three PCA coordinates, each mapped through its own
/// 2nd..98th percentile range of the given points.
std::vector<Eigen::Vector3f> pcaColorsHalf(const PcaBasis& basis, const uint16_t* embeddings,
                                           size_t n, int dim);

}  // namespace proreff
