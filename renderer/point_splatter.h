#pragma once
// Internal: draws points by splatting them on the CPU into a colour + depth image, then
// compositing that with one full-viewport pass. On software rasterisers (llvmpipe) GL_POINTS
// cost ~0.5 us each in the single-threaded geometry stage; this loop is several times faster
// and follows the same rules (square of the point size around the window position, pixel
// centres inside; discs for round points; depth test less). Large clouds are splatted in
// contiguous ranges on several threads, each into its own image, merged in range order: the same
// image as one pass.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <memory>
#include <vector>

namespace proreff {

class ShaderProgram;

namespace detail {

struct SplatInput {
    const std::vector<Eigen::Vector3f>* positions = nullptr;
    const std::vector<float>* scalars = nullptr;           ///< used when mode == 1
    const std::vector<Eigen::Vector3f>* colors = nullptr;  ///< used when mode == 2
    const std::vector<uint8_t>* visible = nullptr;         ///< nullptr: all visible
    const std::array<std::array<uint8_t, 3>, 256>* lut = nullptr;
    int mode = 0;  ///< 0 uniform, 1 scalar, 2 rgb
    Eigen::Vector3f uniformColor, nanColor;
    float rangeMin = 0, rangeScale = 1, pointSize = 3;
    bool round = false;
};

class PointSplatter {
  public:
    PointSplatter();
    ~PointSplatter();
    /// Splats into the current viewport of the bound framebuffer.
    void draw(const SplatInput& in, const Eigen::Matrix4f& viewProjection);
    /// Threads of a splat (one per kPointsPerThread points at most); 0 = the hardware's.
    /// Default 0.
    void setThreads(int threads) { threads_ = threads; }
    static constexpr size_t kPointsPerThread = 100000;

  private:
    void resize(int w, int h);
    std::unique_ptr<ShaderProgram> program_;
    unsigned vao_ = 0, colorTex_ = 0, depthTex_ = 0;
    int width_ = 0, height_ = 0;
    int threads_ = 0;
    std::vector<uint32_t> color_;
    std::vector<float> depth_;
    std::vector<std::vector<uint32_t>> extraColor_;  ///< the images of ranges 1, 2, ...
    std::vector<std::vector<float>> extraDepth_;
};

}  // namespace detail
}  // namespace proreff
