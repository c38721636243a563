#include "app/studio/point_quantity.h"

#include <fmt/core.h>

#include <cmath>

#include "core/errors.h"
#include "core/viz/colormap.h"
#include "renderer/point_positions.h"
#include "renderer/point_renderer.h"

namespace proreff::app {

PointQuantity::PointQuantity(std::string name, RangeFit fit, ValueRange manual)
    : name_(std::move(name)), fit_(fit), manual_(manual), range_(manual) {}

PointQuantity::~PointQuantity() = default;
PointQuantity::PointQuantity(PointQuantity&&) noexcept = default;
PointQuantity& PointQuantity::operator=(PointQuantity&&) noexcept = default;

void PointQuantity::setScalars(std::vector<float> values) {
    scalars_ = std::move(values);
    colors_.clear();
    ++version_;
}

void PointQuantity::setColors(std::vector<Eigen::Vector3f> colors) {
    colors_ = std::move(colors);
    scalars_.clear();
    ++version_;
}

void PointQuantity::clear() {
    scalars_.clear();
    colors_.clear();
    ++version_;
}

void PointQuantity::setColormap(const std::string& name) {
    colormapLut(name);  // throws UsageError listing the maps
    colormap_ = name;
}

void PointQuantity::setFit(RangeFit fit) {
    fit_ = fit;
    fitStale_ = true;
    if (fit == RangeFit::Manual) range_ = manual_;
}

void PointQuantity::setPercentiles(float low, float high) {
    if (!(low >= 0.f && low < high && high <= 100.f))
        throw UsageError(
            fmt::format("percentiles need 0 <= LOW < HIGH <= 100, got {} {}", low, high));
    lowPercent_ = low;
    highPercent_ = high;
    fitStale_ = true;
}

void PointQuantity::setManualRange(float lo, float hi) {
    if (!std::isfinite(lo) || !std::isfinite(hi) || !(lo < hi))
        throw UsageError(fmt::format("range needs LO < HI, got {} {}", lo, hi));
    manual_ = range_ = {lo, hi};
    fit_ = RangeFit::Manual;
    fitStale_ = true;
}

void PointQuantity::setReversed(bool reversed) {
    reversed_ = reversed;
}

void PointQuantity::copyStyle(const PointQuantity& other) {
    colormap_ = other.colormap_;
    fit_ = other.fit_;
    manual_ = other.manual_;
    lowPercent_ = other.lowPercent_;
    highPercent_ = other.highPercent_;
    reversed_ = other.reversed_;
    if (fit_ == RangeFit::Manual) range_ = manual_;
    fitStale_ = true;
}

void PointQuantity::prepare(const std::vector<uint8_t>& mask, uint64_t maskKey) {
    if (!fitStale_ && fittedVersion_ == version_ && fittedMask_ == maskKey) return;
    fitStale_ = false;
    fittedVersion_ = version_;
    fittedMask_ = maskKey;
    histogram_.clear();
    if (scalars_.empty()) return;
    static const std::vector<uint8_t> all;
    const std::vector<uint8_t>& shown = mask.size() == scalars_.size() ? mask : all;
    if (const auto fitted = fitValueRange(scalars_, shown, fit_, lowPercent_, highPercent_))
        range_ = *fitted;
    else if (fit_ == RangeFit::Manual)
        range_ = manual_;
    histogram_ = valueHistogram(scalars_, shown, range_.lo, range_.hi, kHistogramBins);
}

void PointQuantity::draw(const PointPositions& points, const std::vector<uint8_t>& mask,
                         uint64_t maskKey, float pointSize, const Eigen::Matrix4f& view,
                         const Eigen::Matrix4f& projection) {
    const size_t n = points.size();
    if (n == 0) return;
    prepare(mask, maskKey);
    if (!gpu_) gpu_ = std::make_unique<PointRenderer>();
    if (gpuPositions_ != points.version() || gpu_->pointCount() != n) {
        gpu_->usePositions(points);
        gpuPositions_ = points.version();
        gpuVersion_ = 0;
        gpuMaskValid_ = false;
    }
    const bool fits = scalars_.size() == n || colors_.size() == n;
    if (gpuVersion_ != version_) {
        if (fits && !scalars_.empty()) gpu_->setScalars(scalars_);
        if (fits && !colors_.empty()) gpu_->setColors(colors_);
        gpuVersion_ = version_;
    }
    gpu_->setColoring(!fits              ? PointColoring::Uniform
                      : scalars_.empty() ? PointColoring::Rgb
                                         : PointColoring::Scalar);
    if (!gpuMaskValid_ || gpuMask_ != maskKey) {
        if (mask.size() == n)
            gpu_->setVisibility(mask);
        else
            gpu_->clearVisibility();
        gpuMask_ = maskKey;
        gpuMaskValid_ = true;
    }
    if (gpu_->colormapName() != colormap_) gpu_->setColormap(colormap_);
    gpu_->setRange(reversed_ ? range_.hi : range_.lo, reversed_ ? range_.lo : range_.hi);
    gpu_->setPointSize(pointSize);
    gpu_->draw(view, projection);
}

}  // namespace proreff::app
