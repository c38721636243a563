#include "renderer/figure_scenes.h"

#include "renderer/gl_api.h"
#include "renderer/point_renderer.h"
#include "renderer/render_target.h"
#include "renderer/scene_renderer.h"

namespace proreff {

cv::Mat renderFloorPlan(const TriangleMesh& mesh, const std::vector<LineSegment>& segments,
                        const std::vector<Marker>& markers, const Eigen::Vector3f& boxMin,
                        const Eigen::Vector3f& boxMax, float pxPerMetre) {
    const float margin = 0.5f;
    const Eigen::Vector3f lo = boxMin - Eigen::Vector3f(margin, margin, 0);
    const Eigen::Vector3f hi = boxMax + Eigen::Vector3f(margin, margin, 0);
    const int width = std::max(16, int((hi.x() - lo.x()) * pxPerMetre));
    const int height = std::max(16, int((hi.y() - lo.y()) * pxPerMetre));
    const Eigen::Vector3f centre = 0.5f * (lo + hi);
    const float topZ = hi.z() + 1.f;
    const Eigen::Matrix4f view = lookAt({centre.x(), centre.y(), topZ}, {centre.x(), centre.y(), 0},
                                        Eigen::Vector3f::UnitY());
    const float hw = 0.5f * (hi.x() - lo.x()), hh = 0.5f * (hi.y() - lo.y());
    const Eigen::Matrix4f proj = orthographic(-hw, hw, -hh, hh, 0.01f, topZ - lo.z() + 1.f);
    RenderTarget target(width, height);
    target.bind();
    clearBound({1.f, 1.f, 1.f});
    SceneRenderer scene;
    scene.setLightDirection({0.3f, 0.4f, 1.f});
    scene.setAmbient(0.55f);
    scene.upload(mesh);
    scene.draw(view, proj);
    LineRenderer lines;
    lines.setLineWidth(2.f);
    lines.setSegments(segments);
    lines.setMarkers(markers);
    glClear(GL_DEPTH_BUFFER_BIT);  // the graph sits on top of the geometry
    lines.draw(view, proj);
    return target.readRgb();
}

cv::Mat renderCloud(const std::vector<Eigen::Vector3f>& positions, const CloudStyle& style,
                    const OrbitCamera& camera, int width, int height,
                    const std::vector<LineSegment>& overlay) {
    RenderTarget target(width, height);
    target.bind();
    clearBound(style.background);
    PointRenderer points;
    points.setPositions(positions);
    if (!style.colors.empty()) {
        points.setColors(style.colors);
        points.setColoring(PointColoring::Rgb);
    } else {
        points.setScalars(style.scalars);
        points.setColormap(style.colormap);
        points.setRange(style.lo, style.hi);
        points.setColoring(PointColoring::Scalar);
    }
    points.setPointSize(style.pointSize);
    const Eigen::Matrix4f view = camera.view();
    const Eigen::Matrix4f proj = camera.projection(float(width) / float(height));
    points.draw(view, proj);
    if (!overlay.empty()) {
        LineRenderer lines;
        lines.setLineWidth(2.f);
        lines.setSegments(overlay);
        lines.draw(view, proj);
    }
    return target.readRgb();
}

}  // namespace proreff
