#include "core/synthhouse/mesh_builder.h"

#include <algorithm>

namespace proreff {

TriangleMesh buildMesh(const Scene& s) {
    TriangleMesh m;
    for (size_t i = 0; i < s.objects.size(); ++i) {
        const auto instance = static_cast<uint32_t>(i + 1);
        for (const Part& p : s.objects[i].parts) {
            const Eigen::Vector3d lo = p.box.min(), hi = p.box.max();
            if (p.cylinder) {
                const double r = 0.5 * std::min(hi.x() - lo.x(), hi.y() - lo.y());
                const Eigen::Vector3d base(0.5 * (lo.x() + hi.x()), 0.5 * (lo.y() + hi.y()),
                                           lo.z());
                m.addCylinder(base.cast<float>(), static_cast<float>(r),
                              static_cast<float>(hi.z() - lo.z()), p.color, instance, 12);
            } else {
                m.addBox((0.5 * (lo + hi)).cast<float>(), (0.5 * (hi - lo)).cast<float>(), 0.f,
                         p.color, instance);
            }
        }
    }
    return m;
}

}  // namespace proreff
