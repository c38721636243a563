#pragma once
// A per-point quantity the studio shows (the Polyscope idea): scalars through a colour map over a
// range, or a colour per point. It owns its values, its colour map, its range (fitted: auto,
// percentile; or manual; reversed where low is good), its histogram and the GPU side of its
// values, created on the first draw over the cloud's shared positions
// (renderer/point_positions.h); a draw re-sends only what changed since the quantity last drew.
// A current GlContext must outlive a quantity that has drawn.
#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/viz/value_range.h"

namespace proreff {
class PointPositions;
class PointRenderer;
}  // namespace proreff

namespace proreff::app {

class PointQuantity {
  public:
    /// `manual` is the range while the fit is Manual. Defaults: auto fit, [0, 1], viridis, the
    /// 2nd to 98th percentile for the percentile fit.
    explicit PointQuantity(std::string name, RangeFit fit = RangeFit::Auto, ValueRange manual = {});
    ~PointQuantity();
    PointQuantity(PointQuantity&&) noexcept;
    PointQuantity& operator=(PointQuantity&&) noexcept;

    const std::string& name() const { return name_; }
    /// False until values are set (it then draws the points in one grey).
    bool hasValues() const { return !scalars_.empty() || !colors_.empty(); }
    bool isColor() const { return !colors_.empty(); }
    /// Replaces the values (scalars: NaN draws grey); the range is fitted again on next use.
    void setScalars(std::vector<float> values);
    void setColors(std::vector<Eigen::Vector3f> colors);
    void clear();
    const std::vector<float>& scalars() const { return scalars_; }
    const std::vector<Eigen::Vector3f>& colors() const { return colors_; }
    /// Bumped by every change of the values.
    uint64_t version() const { return version_; }

    /// Throws UsageError listing the known maps.
    void setColormap(const std::string& name);
    const std::string& colormap() const { return colormap_; }
    void setFit(RangeFit fit);
    RangeFit fit() const { return fit_; }
    /// The percentile fit's bounds (0 <= low < high <= 100; UsageError otherwise).
    void setPercentiles(float low, float high);
    /// A manual range (the fit becomes Manual). Throws UsageError unless finite and lo < hi.
    void setManualRange(float lo, float hi);
    /// Low values drawn at the bright end of the map (a cost such as the cells' D). Default off.
    void setReversed(bool reversed);
    bool reversed() const { return reversed_; }
    /// Takes `other`'s colour map, fit, manual range, percentiles and reversal (not its values).
    void copyStyle(const PointQuantity& other);

    /// Fits the range (unless Manual) and the histogram to the values where `mask` is nonzero
    /// (empty: all), when the values or the mask (told apart by `maskKey`) changed since.
    void prepare(const std::vector<uint8_t>& mask, uint64_t maskKey);
    /// The range the colour map spans, low to high value (prepare() first).
    ValueRange range() const { return range_; }
    /// Counts of the shown values in kHistogramBins bins over range() (empty for colours).
    const std::vector<uint32_t>& histogram() const { return histogram_; }
    static constexpr int kHistogramBins = 48;

    /// prepare(), then draws the cloud `points` (its positions are on the GPU once, shared by
    /// every quantity drawn over it): values, colour map and mask go to the GPU only when they
    /// changed since this quantity drew, or when the positions are new.
    void draw(const PointPositions& points, const std::vector<uint8_t>& mask, uint64_t maskKey,
              float pointSize, const Eigen::Matrix4f& view, const Eigen::Matrix4f& projection);
    /// The GPU side (null before the first draw): tests read what it re-sent.
    const PointRenderer* gpu() const { return gpu_.get(); }

  private:
    std::string name_;
    std::vector<float> scalars_;
    std::vector<Eigen::Vector3f> colors_;
    uint64_t version_ = 1;
    std::string colormap_ = "viridis";
    RangeFit fit_;
    ValueRange manual_, range_;
    float lowPercent_ = 2.f, highPercent_ = 98.f;
    bool reversed_ = false;
    std::vector<uint32_t> histogram_;
    uint64_t fittedVersion_ = 0, fittedMask_ = 0;
    bool fitStale_ = true;
    std::unique_ptr<PointRenderer> gpu_;
    uint64_t gpuPositions_ = 0, gpuVersion_ = 0, gpuMask_ = 0;
    bool gpuMaskValid_ = false;
};

}  // namespace proreff::app
