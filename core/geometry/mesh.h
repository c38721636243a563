#pragma once
// TriangleMesh: the renderable geometry of a SynthHouse building. Every vertex carries a colour
// and the instance id of the object it belongs to (0 = no object), so one mesh renders RGB,
// depth and instance images.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace proreff {

struct TriangleMesh {
    std::vector<Eigen::Vector3f> positions;  ///< world frame, z up, metres
    std::vector<Eigen::Vector3f> normals;  ///< unit, per vertex (flat shading: faces do not share)
    std::vector<Eigen::Vector3f> colors;   ///< linear RGB in [0, 1]
    std::vector<uint32_t> instances;  ///< instance id per vertex (matches the .house object + 1)
    std::vector<uint32_t> indices;    ///< 3 per triangle

    /// Appends an oriented box: centre, half extents along its own axes, rotation about z
    /// (radians).
    void addBox(const Eigen::Vector3f& center, const Eigen::Vector3f& halfExtents, float yaw,
                const Eigen::Vector3f& color, uint32_t instance);
    /// Appends a vertical cylinder (n sides, capped) standing on its base centre.
    void addCylinder(const Eigen::Vector3f& baseCenter, float radius, float height,
                     const Eigen::Vector3f& color, uint32_t instance, int sides = 16);
    /// Appends another mesh.
    void append(const TriangleMesh& other);

    size_t vertexCount() const { return positions.size(); }
    size_t triangleCount() const { return indices.size() / 3; }
};

}  // namespace proreff
