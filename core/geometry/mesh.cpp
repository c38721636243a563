#include "core/geometry/mesh.h"

#include <Eigen/Geometry>
#include <cmath>

namespace proreff {

namespace {

void addQuad(TriangleMesh& m, const Eigen::Vector3f (&c)[4], const Eigen::Vector3f& n,
             const Eigen::Vector3f& color, uint32_t instance) {
    const auto base = static_cast<uint32_t>(m.positions.size());
    for (const auto& p : c) {
        m.positions.push_back(p);
        m.normals.push_back(n);
        m.colors.push_back(color);
        m.instances.push_back(instance);
    }
    m.indices.insert(m.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
}

}  // namespace

void TriangleMesh::addBox(const Eigen::Vector3f& center, const Eigen::Vector3f& h, float yaw,
                          const Eigen::Vector3f& color, uint32_t instance) {
    const Eigen::Matrix3f r = Eigen::AngleAxisf(yaw, Eigen::Vector3f::UnitZ()).toRotationMatrix();
    auto corner = [&](float sx, float sy, float sz) {
        return Eigen::Vector3f(center + r * Eigen::Vector3f(sx * h.x(), sy * h.y(), sz * h.z()));
    };
    // Each face listed counter-clockwise seen from outside.
    for (int axis = 0; axis < 3; ++axis) {
        for (float s : {-1.f, 1.f}) {
            Eigen::Vector3f n = Eigen::Vector3f::Zero();
            n[axis] = s;
            const int u = (axis + 1) % 3, v = (axis + 2) % 3;
            Eigen::Vector3f q[4];
            const float us[4] = {-1, 1, 1, -1}, vs[4] = {-1, -1, 1, 1};
            for (int i = 0; i < 4; ++i) {
                Eigen::Vector3f l;
                l[axis] = s;
                l[u] = us[i] * s;  // flip winding on the negative face
                l[v] = vs[i];
                q[i] = corner(l.x(), l.y(), l.z());
            }
            addQuad(*this, q, r * n, color, instance);
        }
    }
}

void TriangleMesh::addCylinder(const Eigen::Vector3f& b, float radius, float height,
                               const Eigen::Vector3f& color, uint32_t instance, int sides) {
    const float step = 2.f * static_cast<float>(M_PI) / static_cast<float>(sides);
    const Eigen::Vector3f up(0, 0, height);
    for (int i = 0; i < sides; ++i) {
        const float a0 = step * static_cast<float>(i), a1 = step * static_cast<float>(i + 1);
        const Eigen::Vector3f d0(std::cos(a0), std::sin(a0), 0), d1(std::cos(a1), std::sin(a1), 0);
        const Eigen::Vector3f p0 = b + radius * d0, p1 = b + radius * d1;
        const Eigen::Vector3f q[4] = {p0, p1, p1 + up, p0 + up};
        addQuad(*this, q, (d0 + d1).normalized(), color, instance);
        // Caps as degenerate quads (a triangle fan slice each).
        const Eigen::Vector3f top[4] = {b + up, p0 + up, p1 + up, p1 + up};
        addQuad(*this, top, Eigen::Vector3f::UnitZ(), color, instance);
        const Eigen::Vector3f bottom[4] = {b, p1, p0, p0};
        addQuad(*this, bottom, -Eigen::Vector3f::UnitZ(), color, instance);
    }
}

void TriangleMesh::append(const TriangleMesh& o) {
    const auto base = static_cast<uint32_t>(positions.size());
    positions.insert(positions.end(), o.positions.begin(), o.positions.end());
    normals.insert(normals.end(), o.normals.begin(), o.normals.end());
    colors.insert(colors.end(), o.colors.begin(), o.colors.end());
    instances.insert(instances.end(), o.instances.begin(), o.instances.end());
    for (uint32_t i : o.indices) indices.push_back(base + i);
}

}  // namespace proreff
