#pragma once
// An independent double-precision reference of f, g, Rodrigues and the cosine NLL, written
// straight from the documented parameter layout (param_layout.h), for the field tests.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <vector>

#include "core/field/align_model.h"
#include "core/field/field_model.h"
#include "core/field/triplet_batch.h"

namespace proreff::test {

using Md = Eigen::MatrixXd;
using Vd = Eigen::VectorXd;

/// Weight [out, in] row-major at `offset` as a double matrix.
inline Md weightAt(const std::vector<double>& p, const TensorSpec& s) {
    Md w(s.shape[0], s.shape[1]);
    for (int r = 0; r < s.shape[0]; ++r)
        for (int c = 0; c < s.shape[1]; ++c)
            w(r, c) = p[s.offset + std::size_t(r) * s.shape[1] + c];
    return w;
}

inline Vd biasAt(const std::vector<double>& p, const TensorSpec& s) {
    Vd b(s.shape[0]);
    for (int r = 0; r < s.shape[0]; ++r) b(r) = p[s.offset + r];
    return b;
}

inline Vd relu(const Vd& x) {
    return x.cwiseMax(0.0);
}

inline Eigen::Vector3d rotate(const Eigen::Vector3d& r, const Eigen::Vector3d& v) {
    const double t = r.norm();
    if (t < 1e-12) return v;
    const Eigen::Vector3d k = r / t;
    return v * std::cos(t) + k.cross(v) * std::sin(t) + k * k.dot(v) * (1 - std::cos(t));
}

/// The layers of f (or g) as double matrices, built once from a flat parameter buffer.
struct RefLayers {
    std::vector<Md> w;
    std::vector<Vd> b;
    RefLayers(const std::vector<double>& p, const std::vector<TensorSpec>& specs) {
        for (std::size_t i = 0; i < specs.size(); i += 2) {
            w.push_back(weightAt(p, specs[i]));
            b.push_back(biasAt(p, specs[i + 1]));
        }
    }
};

/// mu (unit, E) and sigma^2 of f(q, v).
inline double fieldForward(int E, const RefLayers& f, const Vd& q, const Eigen::Vector3d& v,
                           Vd& mu) {
    Vd x(E + 3);
    x << q, v;
    Vd h = x;
    for (int l = 0; l < 8; ++l) {
        if (l == 5) {
            Vd cat(x.size() + h.size());
            cat << x, h;
            h = cat;
        }
        h = relu(f.w[l] * h + f.b[l]);
    }
    const Vd o = f.w[8] * h + f.b[8];
    mu = o.head(E) / o.head(E).norm();
    return std::log1p(std::exp(o(E))) + 1e-4;
}

inline double fieldForward(int E, const std::vector<double>& p, const Vd& q,
                           const Eigen::Vector3d& v, Vd& mu) {
    return fieldForward(E, RefLayers(p, fieldTensorSpecs(E)), q, v, mu);
}

inline Eigen::Vector3d alignForward(const RefLayers& g, const Vd& q, const Eigen::Vector3d& v,
                                    const Vd& t) {
    Vd x(q.size() + 3 + t.size());
    x << q, v, t;
    Vd h = relu(g.w[0] * x + g.b[0]);
    h = relu(g.w[1] * h + g.b[1]);
    return g.w[2] * h + g.b[2];
}

inline double cosineNll(const Vd& target, const Vd& mu, double var) {
    const double c = target.dot(mu) / target.norm();
    return (1 - c) * (1 - c) / (2 * var) + 0.5 * std::log(var);
}

/// Mean loss of a batch; `align` empty: no alignment.
inline double batchLoss(const TripletBatch& b, const std::vector<double>& field,
                        const std::vector<double>& align) {
    const int E = b.dim();
    const RefLayers f(field, fieldTensorSpecs(E));
    const RefLayers g(align.empty() ? std::vector<double>(totalSize(alignTensorSpecs(E))) : align,
                      alignTensorSpecs(E));
    double sum = 0;
    for (int t = 0; t < b.numTriplets(); ++t) {
        const Vd q = b.points.col(b.qIndex[t]).cast<double>();
        const Vd tq = b.points.col(b.tIndex[t]).cast<double>();
        Eigen::Vector3d v = b.offsets.col(t).cast<double>();
        if (!align.empty()) v = rotate(alignForward(g, q, v, tq), v);
        Vd mu;
        const double var = fieldForward(E, f, q, v, mu);
        sum += cosineNll(tq, mu, var);
    }
    return sum / b.numTriplets();
}

inline std::vector<double> toDouble(const std::vector<float>& p) {
    return std::vector<double>(p.begin(), p.end());
}

}  // namespace proreff::test
