#pragma once
// Hand-made observations for the semantic map and planner tests.
#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/io/float16.h"
#include "core/search/semantic_map.h"
#include "core/util/rng.h"

namespace proreff::test {

/// Points with positions and float32 embeddings; add() them to a map as float16.
struct Observation {
    int dim = 0;
    std::vector<float> positions;  ///< 3 per point
    std::vector<float> rows;       ///< dim per point

    size_t size() const { return positions.size() / 3; }
    void push(const Eigen::Vector3f& p, const std::vector<float>& e) {
        positions.insert(positions.end(), {p.x(), p.y(), p.z()});
        rows.insert(rows.end(), e.begin(), e.end());
    }
    void addTo(SemanticMap& map) const {
        std::vector<uint16_t> halves(rows.size());
        floatsToHalves(rows.data(), halves.data(), rows.size());
        map.add(positions.data(), halves.data(), size());
    }
};

inline std::vector<float> basis(int dim, int axis) {
    std::vector<float> e(static_cast<size_t>(dim), 0.f);
    e[static_cast<size_t>(axis)] = 1.f;
    return e;
}

/// A unit vector near one of the basis vectors `axes` (chosen round-robin by i), with Gaussian
/// noise of norm about `spread`.
inline std::vector<float> nearAxes(Rng& rng, int dim, const std::vector<int>& axes, int i,
                                   double spread) {
    std::vector<float> e = basis(dim, axes[static_cast<size_t>(i) % axes.size()]);
    double n2 = 0;
    for (float& x : e) {
        x += static_cast<float>(rng.normal(0, spread / std::sqrt(double(dim))));
        n2 += double(x) * x;
    }
    for (float& x : e) x = static_cast<float>(x / std::sqrt(n2));
    return e;
}

/// n points of a cluster mixture `axes`, positions uniform in a disc of `radius` around `centre`
/// (same z).
inline Observation clusterPatch(Rng& rng, int dim, const std::vector<int>& axes, int n,
                                const Eigen::Vector3f& centre, double radius, double spread) {
    Observation o;
    o.dim = dim;
    for (int i = 0; i < n; ++i) {
        const double a = rng.uniform(0, 2 * M_PI), r = radius * std::sqrt(rng.uniform());
        const Eigen::Vector3f p =
            centre + Eigen::Vector3f(float(r * std::cos(a)), float(r * std::sin(a)), 0.f);
        o.push(p, nearAxes(rng, dim, axes, i, spread));
    }
    return o;
}

}  // namespace proreff::test
