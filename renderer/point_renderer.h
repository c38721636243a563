#pragma once
// PointRenderer: a point cloud whose positions are uploaded once; its quantities live in their
// own buffers and are re-uploaded alone when they change (a scalar per point through a colour map
// with a settable range, or an RGB colour per point) plus an optional visibility mask.
// A current GlContext must outlive it.
#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace proreff {

class PointPositions;
class ShaderProgram;
namespace detail {
class PointSplatter;
}

enum class PointColoring { Uniform, Scalar, Rgb };

/// How points reach the framebuffer. Auto: CpuSplat on software rasterisers (llvmpipe, softpipe),
/// where GL_POINTS cost ~0.5 us each, GlPoints on hardware. Both give the same image.
enum class PointPath { Auto, GlPoints, CpuSplat };

class PointRenderer {
  public:
    PointRenderer();
    ~PointRenderer();
    PointRenderer(const PointRenderer&) = delete;
    PointRenderer& operator=(const PointRenderer&) = delete;

    /// Uploads the positions; drops scalars, colours and mask when the count changes.
    void setPositions(const std::vector<Eigen::Vector3f>& positions);
    /// Draws over `shared` positions instead of its own (nothing is uploaded; scalars, colours
    /// and mask go when the count changes). `shared` must outlive the draws; call again when it
    /// was set() anew.
    void usePositions(const PointPositions& shared);
    /// One value per point (NaN draws in the NaN colour); switches colouring to Scalar.
    /// Throws UsageError when the count differs from the positions'.
    void setScalars(const std::vector<float>& values);
    /// One colour per point in [0, 1]; switches colouring to Rgb. Throws UsageError on a count
    /// mismatch.
    void setColors(const std::vector<Eigen::Vector3f>& colors);
    /// Nonzero = drawn. Throws UsageError on a count mismatch.
    void setVisibility(const std::vector<uint8_t>& visible);
    /// Every point drawn again.
    void clearVisibility();

    /// Throws UsageError listing the known maps. Default "viridis".
    void setColormap(const std::string& name);
    /// Scalars mapped to [0, 1] over [min, max] (clamped). Default [0, 1].
    void setRange(float minValue, float maxValue);
    /// Sets the range to the finite minimum and maximum of the current scalars.
    void fitRangeToScalars();
    void setColoring(PointColoring coloring) { coloring_ = coloring; }
    /// Colour of Uniform colouring. Default mid grey.
    void setUniformColor(const Eigen::Vector3f& color) { uniformColor_ = color; }
    void setNanColor(const Eigen::Vector3f& color) { nanColor_ = color; }
    /// Pixel size of a point. Default 3.
    void setPointSize(float pixels) { pointSize_ = pixels; }
    /// Discs instead of squares. Default false.
    void setRound(bool round) { round_ = round; }

    /// Default Auto.
    void setPath(PointPath path) { path_ = path; }
    /// The path draw() takes (Auto resolved for the current context).
    PointPath activePath() const;

    /// Draws into the bound framebuffer with depth testing.
    void draw(const Eigen::Matrix4f& view, const Eigen::Matrix4f& projection);

    size_t pointCount() const { return count_; }
    float rangeMin() const { return min_; }
    float rangeMax() const { return max_; }
    const std::string& colormapName() const { return colormap_; }
    PointColoring coloring() const { return coloring_; }

    /// How often each buffer went to the GPU (so callers and tests can see what was re-sent).
    struct UploadCounts {
        int positions = 0, scalars = 0, colors = 0, visibility = 0, colormap = 0;
    };
    const UploadCounts& uploads() const { return uploads_; }

  private:
    void requireCount(size_t n, const char* what) const;
    /// A new point count: the values and the mask go.
    void resetCount(size_t n);
    /// Points the VAO's position attribute at `vbo`.
    void bindPositionBuffer(unsigned vbo);
    void uploadColormap();

    std::unique_ptr<ShaderProgram> program_;
    std::unique_ptr<detail::PointSplatter> splatter_;
    PointPath path_ = PointPath::Auto;
    bool softwareGl_ = false;
    std::vector<Eigen::Vector3f> positions_, colors_;
    const PointPositions* shared_ = nullptr;  ///< drawn over instead of positions_ when set
    std::vector<uint8_t> visible_;
    unsigned vao_ = 0, positionVbo_ = 0, scalarVbo_ = 0, colorVbo_ = 0, visibleVbo_ = 0;
    unsigned lutTexture_ = 0;
    size_t count_ = 0;
    bool hasScalars_ = false, hasColors_ = false, hasMask_ = false, round_ = false;
    std::vector<float> scalars_;
    PointColoring coloring_ = PointColoring::Uniform;
    std::string colormap_ = "viridis";
    float min_ = 0.f, max_ = 1.f, pointSize_ = 3.f;
    Eigen::Vector3f uniformColor_{0.5f, 0.5f, 0.5f}, nanColor_{0.6f, 0.6f, 0.6f};
    UploadCounts uploads_;
};

}  // namespace proreff
