#pragma once
// SceneView: what the studio draws, on the renderer classes: the building mesh, the point cloud
// (its positions on the GPU once, coloured by the point quantity a view shows:
// app/studio/point_quantity.h), the navigation graph,
// the 3 m cells, object boxes and the pick marker. A current GlContext must outlive it.
#include <Eigen/Core>
#include <memory>
#include <optional>
#include <vector>

#include "app/studio/point_quantity.h"
#include "app/studio/studio_state.h"
#include "core/geometry/mesh.h"
#include "core/geometry/view_math.h"
#include "renderer/line_renderer.h"
#include "renderer/point_positions.h"
#include "renderer/point_renderer.h"
#include "renderer/scene_renderer.h"

namespace proreff::app {

/// A rectangle of the default framebuffer: GL's bottom-up rows.
struct Viewport {
    int x = 0, y = 0, width = 1, height = 1;
};

class SceneView {
  public:
    SceneView();
    ~SceneView();

    void setMesh(const TriangleMesh& mesh);
    /// The cloud's positions: to the GPU once, shared by every quantity drawn over them.
    void setPoints(const std::vector<Eigen::Vector3f>& positions);
    /// The floor / ceiling-cut mask, counted for the status bar; empty: all shown.
    void setVisibility(const std::vector<uint8_t>& visible);
    void setGraph(const std::vector<LineSegment>& edges, const std::vector<Marker>& markers);
    void setCells(const std::vector<LineSegment>& edges);
    void setObjects(const std::vector<LineSegment>& edges);
    /// nullopt hides the marker.
    void setPickMarker(const std::optional<Eigen::Vector3f>& position);

    /// Draws the enabled layers into viewport vp of the bound default framebuffer, the points
    /// as `points` shows them (null: one grey) where `mask` (told apart by maskKey) is nonzero.
    void draw(const Viewport& vp, const OrbitCamera& camera, const Layers& layers,
              PointQuantity* points, const std::vector<uint8_t>& mask, uint64_t maskKey,
              float pointSize);
    /// The cloud on the GPU (renderer/point_positions.h).
    const PointPositions& points() const { return *points_; }
    size_t pointCount() const { return points_->size(); }
    size_t visibleCount() const { return visibleCount_; }

  private:
    SceneRenderer mesh_;
    bool hasMesh_ = false;
    PointQuantity grey_{"none"};  ///< what a view without a quantity draws
    std::unique_ptr<PointPositions> points_;
    size_t visibleCount_ = 0;
    LineRenderer graph_, cells_, objects_, pick_;
};

/// The 12 edges of an axis-aligned box.
void appendBoxEdges(std::vector<LineSegment>& out, const Eigen::Vector3f& lo,
                    const Eigen::Vector3f& hi, const Eigen::Vector3f& color);

}  // namespace proreff::app
