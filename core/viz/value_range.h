#pragma once
// The range a colour map spans over a per-point quantity, and the histogram of its values: fitted
// to the finite minimum and maximum (auto), to two percentiles (robust to a few outliers), or set
// by hand (manual). GL-free; the studio's point quantities (app/studio/point_quantity.h) use it.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace proreff {

enum class RangeFit { Auto, Percentile, Manual };

/// "auto", "percentile", "manual".
const char* rangeFitName(RangeFit fit);
/// nullopt for an unknown name.
std::optional<RangeFit> parseRangeFit(const std::string& name);

struct ValueRange {
    float lo = 0.f, hi = 1.f;
};

/// The range of the finite values whose mask entry is nonzero (an empty mask: every value):
/// min to max (Auto) or the lowPercent-th to highPercent-th percentile (Percentile, nearest
/// rank). A range of one value is widened to [v, v + 1e-3]. nullopt when there is no finite
/// value, or for Manual (nothing to fit). Throws UsageError when the mask's size differs or the
/// percentiles are not 0 <= low < high <= 100.
std::optional<ValueRange> fitValueRange(const std::vector<float>& values,
                                        const std::vector<uint8_t>& mask, RangeFit fit,
                                        float lowPercent = 2.f, float highPercent = 98.f);

/// Counts of the finite masked-in values in `bins` equal bins over [lo, hi] (lo > hi allowed: the
/// bins then run from hi to lo); values outside fall into the end bins. Throws UsageError for
/// bins < 1, a mask of another size or lo == hi.
std::vector<uint32_t> valueHistogram(const std::vector<float>& values,
                                     const std::vector<uint8_t>& mask, float lo, float hi,
                                     int bins);

}  // namespace proreff
