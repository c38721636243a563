#include "app/studio/scene_view.h"

#include <algorithm>

#include "renderer/render_target.h"

namespace proreff::app {

SceneView::SceneView() : points_(std::make_unique<PointPositions>()) {
    graph_.setLineWidth(2.f);
    pick_.setLineWidth(2.f);
}

void SceneView::setMesh(const TriangleMesh& mesh) {
    hasMesh_ = mesh.triangleCount() > 0;
    if (hasMesh_) mesh_.upload(mesh);
}

SceneView::~SceneView() = default;

void SceneView::setPoints(const std::vector<Eigen::Vector3f>& positions) {
    points_->set(positions);
    visibleCount_ = positions.size();
}

void SceneView::setVisibility(const std::vector<uint8_t>& visible) {
    visibleCount_ =
        visible.empty() ? points_->size() : size_t(std::count(visible.begin(), visible.end(), 1));
}

void SceneView::setGraph(const std::vector<LineSegment>& edges,
                         const std::vector<Marker>& markers) {
    graph_.setSegments(edges);
    graph_.setMarkers(markers);
}

void SceneView::setCells(const std::vector<LineSegment>& edges) {
    cells_.setSegments(edges);
}

void SceneView::setObjects(const std::vector<LineSegment>& edges) {
    objects_.setSegments(edges);
}

void SceneView::setPickMarker(const std::optional<Eigen::Vector3f>& position) {
    if (!position) {
        pick_.setMarkers({});
        pick_.setSegments({});
        return;
    }
    pick_.setMarkers({{*position, {1.f, 0.1f, 0.1f}, 14.f, MarkerShape::Sphere}});
    const Eigen::Vector3f up = *position + Eigen::Vector3f(0, 0, 0.6f);
    pick_.setSegments({{*position, up, {1.f, 0.1f, 0.1f}}});
}

void SceneView::draw(const Viewport& vp, const OrbitCamera& camera, const Layers& layers,
                     PointQuantity* points, const std::vector<uint8_t>& mask, uint64_t maskKey,
                     float pointSize) {
    setBoundViewport(vp.x, vp.y, vp.width, vp.height);
    const Eigen::Matrix4f view = camera.view();
    const Eigen::Matrix4f proj = camera.projection(float(vp.width) / float(std::max(vp.height, 1)));
    if (layers.mesh && hasMesh_) mesh_.draw(view, proj);
    if (layers.points && points_->size() > 0)
        (points ? *points : grey_).draw(*points_, mask, maskKey, pointSize, view, proj);
    if (layers.cells) cells_.draw(view, proj);
    if (layers.objects) objects_.draw(view, proj);
    if (layers.graph) graph_.draw(view, proj);
    pick_.draw(view, proj);
}

void appendBoxEdges(std::vector<LineSegment>& out, const Eigen::Vector3f& lo,
                    const Eigen::Vector3f& hi, const Eigen::Vector3f& color) {
    auto corner = [&](int i) {
        return Eigen::Vector3f(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(),
                               i & 4 ? hi.z() : lo.z());
    };
    for (int i = 0; i < 8; ++i)
        for (int bit : {1, 2, 4})
            if (!(i & bit)) out.push_back({corner(i), corner(i | bit), color});
}

}  // namespace proreff::app
