#include "core/search/bootstrap.h"

#include <algorithm>
#include <cmath>

#include "core/util/rng.h"

namespace proreff {

Interval bootstrapMean(const std::vector<double>& values, uint64_t seed, int resamples,
                       double level) {
    Interval out;
    if (values.empty() || resamples < 1) return out;
    Rng rng(seed);
    const int n = int(values.size());
    std::vector<double> means(static_cast<size_t>(resamples));
    for (double& m : means) {
        double sum = 0;
        for (int i = 0; i < n; ++i) sum += values[size_t(rng.uniformInt(0, n - 1))];
        m = sum / n;
    }
    std::sort(means.begin(), means.end());
    const double tail = (1.0 - level) / 2.0;
    const auto at = [&](double q) {
        return means[size_t(std::clamp(std::lround(q * (resamples - 1)), 0L, long(resamples - 1)))];
    };
    out.lo = at(tail);
    out.hi = at(1.0 - tail);
    return out;
}

}  // namespace proreff
