#pragma once
// SceneRenderer: a TriangleMesh uploaded once, rendered from CameraViews into RGB, metric depth
// and instance images (the rig images of a viewpoint), or drawn into the bound framebuffer.
// A current GlContext must outlive it.
#include <Eigen/Core>
#include <memory>
#include <opencv2/core.hpp>

#include "core/geometry/camera.h"
#include "core/geometry/mesh.h"

namespace proreff {

namespace detail {
class Framebuffer;
}
class ShaderProgram;

struct RigImages {
    cv::Mat rgb;       ///< CV_8UC3, RGB order, top row first
    cv::Mat depth;     ///< CV_32FC1, axial depth in metres, 0 where nothing was hit
    cv::Mat instance;  ///< CV_16UC1, instance id, 0 = none
};

/// Wall-clock split of the last render(): drawing (until glFinish) and reading the three images.
struct RenderTimings {
    double drawMs = 0, readbackMs = 0;
};

class SceneRenderer {
  public:
    SceneRenderer();
    ~SceneRenderer();
    SceneRenderer(const SceneRenderer&) = delete;
    SceneRenderer& operator=(const SceneRenderer&) = delete;

    /// Replaces the GPU copy of the mesh. Throws UsageError when the per-vertex arrays differ in
    /// size, an index is out of range, or an instance id exceeds 65535.
    void upload(const TriangleMesh& mesh);
    size_t triangleCount() const { return indexCount_ / 3; }

    /// Renders offscreen at the camera's intrinsic size. Projection agrees with project().
    RigImages render(const CameraView& cam);

    const RenderTimings& lastTimings() const { return timings_; }

    /// Draws the shaded mesh into the bound framebuffer (depth test on, no clearing).
    void draw(const Eigen::Matrix4f& view, const Eigen::Matrix4f& projection);

    /// Near and far planes of render(), metres. Default 0.05 and 100.
    void setDepthRange(float nearZ, float farZ);
    /// Ambient share of the shading in [0, 1]. Default 0.35.
    void setAmbient(float ambient) { ambient_ = ambient; }
    /// World-frame direction towards the light. Default (0.3, 0.5, 1), normalised.
    void setLightDirection(const Eigen::Vector3f& toLight) { light_ = toLight.normalized(); }

  private:
    void drawMesh(const Eigen::Matrix4f& view, const Eigen::Matrix4f& projection);

    std::unique_ptr<ShaderProgram> program_;
    std::unique_ptr<detail::Framebuffer> fb_;
    unsigned vao_ = 0, vbo_ = 0, ebo_ = 0;
    size_t indexCount_ = 0;
    RenderTimings timings_;
    float near_ = 0.05f, far_ = 100.f, ambient_ = 0.35f;
    Eigen::Vector3f light_ = Eigen::Vector3f(0.3f, 0.5f, 1.f).normalized();
};

}  // namespace proreff
