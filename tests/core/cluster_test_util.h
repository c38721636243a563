#pragma once
// Planted clusters of unit vectors for the clustering tests.
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/util/rng.h"

namespace proreff::test {

struct PlantedSet {
    int dim = 0;
    std::vector<float> rows;  ///< n x dim, unit rows
    std::vector<int> label;   ///< planted cluster of each row
    size_t n() const { return label.size(); }
};

/// k clusters around the basis vectors e_0 .. e_{k-1} (dim >= k), perCluster points each, every
/// point the centre plus Gaussian noise of norm about `spread` (radians, roughly), normalised.
/// Rows are interleaved (row i belongs to cluster i % k).
inline PlantedSet plantedClusters(int k, int perCluster, int dim, double spread, uint64_t seed) {
    Rng rng(seed);
    PlantedSet s;
    s.dim = dim;
    const double sd = spread / std::sqrt(static_cast<double>(dim));
    for (int i = 0; i < k * perCluster; ++i) {
        const int c = i % k;
        std::vector<double> x(static_cast<size_t>(dim));
        double norm2 = 0;
        for (int e = 0; e < dim; ++e) {
            x[e] = (e == c ? 1.0 : 0.0) + rng.normal(0, sd);
            norm2 += x[e] * x[e];
        }
        for (double v : x) s.rows.push_back(static_cast<float>(v / std::sqrt(norm2)));
        s.label.push_back(c);
    }
    return s;
}

/// Rotates every consecutive coordinate pair (2i, 2i+1) by theta: for an even dim every unit
/// vector moves by exactly theta radians and all angles between vectors are kept.
inline std::vector<float> rotatePairs(const std::vector<float>& rows, int dim, double theta) {
    std::vector<float> out(rows.size());
    const double c = std::cos(theta), s = std::sin(theta);
    for (size_t r = 0; r < rows.size() / dim; ++r) {
        const float* x = rows.data() + r * dim;
        float* y = out.data() + r * dim;
        for (int e = 0; e + 1 < dim; e += 2) {
            y[e] = static_cast<float>(c * x[e] - s * x[e + 1]);
            y[e + 1] = static_cast<float>(s * x[e] + c * x[e + 1]);
        }
        if (dim % 2) y[dim - 1] = x[dim - 1];
    }
    return out;
}

}  // namespace proreff::test
