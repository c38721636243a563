#pragma once
// Offscreen scenes for figures and screenshots: a top-down floor plan (mesh + graph + markers) and
// a point cloud seen by an orbit camera. Each call needs a current GlContext and returns RGB.
#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "core/geometry/mesh.h"
#include "core/geometry/view_math.h"
#include "renderer/line_renderer.h"

namespace proreff {

/// Orthographic top-down view of boxMin..boxMax (x right, y up in the image), `pxPerMetre` pixels
/// per metre plus a margin; the mesh is lit from above, segments and markers drawn over it.
cv::Mat renderFloorPlan(const TriangleMesh& mesh, const std::vector<LineSegment>& segments,
                        const std::vector<Marker>& markers, const Eigen::Vector3f& boxMin,
                        const Eigen::Vector3f& boxMax, float pxPerMetre = 40.f);

struct CloudStyle {
    std::vector<Eigen::Vector3f> colors;  ///< per point RGB, or empty to use scalars
    std::vector<float> scalars;           ///< per point, mapped through colormap over [lo, hi]
    std::string colormap = "viridis";
    float lo = 0.f, hi = 1.f;
    float pointSize = 2.f;
    Eigen::Vector3f background{1.f, 1.f, 1.f};
};

/// The points drawn from `camera` into a width x height image.
cv::Mat renderCloud(const std::vector<Eigen::Vector3f>& positions, const CloudStyle& style,
                    const OrbitCamera& camera, int width, int height,
                    const std::vector<LineSegment>& overlay = {});

}  // namespace proreff
