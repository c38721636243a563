#pragma once
// LineRenderer: coloured line segments (navigation graph edges, agent paths) and markers
// (viewpoints as shaded spheres or flat squares of a pixel size). A current GlContext must
// outlive it.
#include <Eigen/Core>
#include <memory>
#include <vector>

namespace proreff {

class ShaderProgram;

struct LineSegment {
    Eigen::Vector3f a, b;
    Eigen::Vector3f color{1.f, 1.f, 1.f};
};

enum class MarkerShape { Sphere, Square };

struct Marker {
    Eigen::Vector3f position;
    Eigen::Vector3f color{1.f, 1.f, 1.f};
    float sizePx = 8.f;
    MarkerShape shape = MarkerShape::Sphere;
};

class LineRenderer {
  public:
    LineRenderer();
    ~LineRenderer();
    LineRenderer(const LineRenderer&) = delete;
    LineRenderer& operator=(const LineRenderer&) = delete;

    /// Replaces the segments (uploaded once here, not per frame).
    void setSegments(const std::vector<LineSegment>& segments);
    /// Replaces the markers.
    void setMarkers(const std::vector<Marker>& markers);
    /// Pixel width of lines; widths above what the driver supports are clamped. Default 1.
    void setLineWidth(float pixels) { lineWidth_ = pixels; }

    /// Draws segments, then markers, into the bound framebuffer with depth testing.
    void draw(const Eigen::Matrix4f& view, const Eigen::Matrix4f& projection);

    size_t segmentCount() const { return segments_; }
    size_t markerCount() const { return markers_; }

  private:
    std::unique_ptr<ShaderProgram> lines_, markerProgram_;
    unsigned lineVao_ = 0, lineVbo_ = 0, markerVao_ = 0, markerVbo_ = 0;
    size_t segments_ = 0, markers_ = 0;
    float lineWidth_ = 1.f;
};

}  // namespace proreff
