#pragma once
// Rodrigues' rotation: the axis-angle vector r (angle |r| radians about r/|r|) applied to v,
// R(r) v = cos(t) v + sin(t)/t (r x v) + (1 - cos(t))/t^2 (r . v) r,  t = |r|,
// and its gradient with respect to r. Exact at r = 0 (series below t^2 = 1e-2).
#include <cmath>

namespace proreff {

template <class T>
struct RodriguesCoeffs {
    T c, a, b;  // cos t, sin t / t, (1 - cos t) / t^2
    T da, db;   // (d a / d t) / t and (d b / d t) / t
};

template <class T>
RodriguesCoeffs<T> rodriguesCoeffs(T theta2) {
    RodriguesCoeffs<T> k;
    if (theta2 < T(1e-2)) {
        const T t4 = theta2 * theta2;
        k.c = T(1) - theta2 / T(2) + t4 / T(24) - t4 * theta2 / T(720);
        k.a = T(1) - theta2 / T(6) + t4 / T(120) - t4 * theta2 / T(5040);
        k.b = T(0.5) - theta2 / T(24) + t4 / T(720) - t4 * theta2 / T(40320);
        k.da = T(-1) / T(3) + theta2 / T(30) - t4 / T(840);
        k.db = T(-1) / T(12) + theta2 / T(180) - t4 / T(6720);
    } else {
        const T t = std::sqrt(theta2);
        k.c = std::cos(t);
        k.a = std::sin(t) / t;
        k.b = (T(1) - k.c) / theta2;
        k.da = (k.c - k.a) / theta2;
        k.db = (k.a - T(2) * k.b) / theta2;
    }
    return k;
}

/// out = R(r) v. `out` must not alias r or v.
template <class T>
void rodriguesRotate(const T* r, const T* v, T* out) {
    const auto k = rodriguesCoeffs(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
    const T rv = r[0] * v[0] + r[1] * v[1] + r[2] * v[2];
    const T cx = r[1] * v[2] - r[2] * v[1];
    const T cy = r[2] * v[0] - r[0] * v[2];
    const T cz = r[0] * v[1] - r[1] * v[0];
    out[0] = k.c * v[0] + k.a * cx + k.b * rv * r[0];
    out[1] = k.c * v[1] + k.a * cy + k.b * rv * r[1];
    out[2] = k.c * v[2] + k.a * cz + k.b * rv * r[2];
}

/// gradR = d(g . R(r) v) / dr for the upstream gradient g = dL/d(R(r) v).
template <class T>
void rodriguesRotateBackward(const T* r, const T* v, const T* g, T* gradR) {
    const auto k = rodriguesCoeffs(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
    const T rv = r[0] * v[0] + r[1] * v[1] + r[2] * v[2];
    const T gv = g[0] * v[0] + g[1] * v[1] + g[2] * v[2];
    const T gr = g[0] * r[0] + g[1] * r[1] + g[2] * r[2];
    const T cx = r[1] * v[2] - r[2] * v[1];
    const T cy = r[2] * v[0] - r[0] * v[2];
    const T cz = r[0] * v[1] - r[1] * v[0];
    const T gCross = g[0] * cx + g[1] * cy + g[2] * cz;  // g . (r x v)
    // v x g: the gradient of g . (r x v) = r . (v x g)
    const T vgx = v[1] * g[2] - v[2] * g[1];
    const T vgy = v[2] * g[0] - v[0] * g[2];
    const T vgz = v[0] * g[1] - v[1] * g[0];
    const T radial = -k.a * gv + k.da * gCross + k.db * gr * rv;
    gradR[0] = radial * r[0] + k.a * vgx + k.b * (g[0] * rv + v[0] * gr);
    gradR[1] = radial * r[1] + k.a * vgy + k.b * (g[1] * rv + v[1] * gr);
    gradR[2] = radial * r[2] + k.a * vgz + k.b * (g[2] * rv + v[2] * gr);
}

}  // namespace proreff
