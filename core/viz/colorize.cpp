#include "core/viz/colorize.h"

#include <cmath>

#include "core/errors.h"
#include "core/viz/colormap.h"

namespace proreff {

cv::Mat colorizeScalar(const cv::Mat& values, float minValue, float maxValue,
                       const std::string& map, bool zeroIsEmpty, const cv::Vec3b& emptyColor) {
    if (values.type() != CV_32FC1) throw UsageError("colorizeScalar needs a CV_32FC1 image");
    const auto lut = colormapLut(map);
    const float scale = maxValue != minValue ? 1.f / (maxValue - minValue) : 0.f;
    cv::Mat out(values.size(), CV_8UC3);
    for (int y = 0; y < values.rows; ++y) {
        const float* in = values.ptr<float>(y);
        auto* px = out.ptr<cv::Vec3b>(y);
        for (int x = 0; x < values.cols; ++x) {
            if (zeroIsEmpty && in[x] == 0.f) {
                px[x] = emptyColor;
                continue;
            }
            float t = (in[x] - minValue) * scale;
            t = std::isnan(t) ? 0.f : std::fmin(std::fmax(t, 0.f), 1.f);
            const auto& c = lut[static_cast<size_t>(std::lround(t * 255.f))];
            px[x] = cv::Vec3b(c[0], c[1], c[2]);
        }
    }
    return out;
}

cv::Vec3b instanceColor(uint16_t id) {
    if (id == 0) return {0, 0, 0};
    uint32_t h = id * 2654435761u;
    h ^= h >> 15;
    h *= 2246822519u;
    h ^= h >> 13;
    // Keep every channel away from black so ids never look like "none".
    return {static_cast<uint8_t>(64 + (h & 0xbf)), static_cast<uint8_t>(64 + ((h >> 8) & 0xbf)),
            static_cast<uint8_t>(64 + ((h >> 16) & 0xbf))};
}

cv::Mat colorizeInstances(const cv::Mat& ids) {
    if (ids.type() != CV_16UC1) throw UsageError("colorizeInstances needs a CV_16UC1 image");
    cv::Mat out(ids.size(), CV_8UC3);
    for (int y = 0; y < ids.rows; ++y) {
        const auto* in = ids.ptr<uint16_t>(y);
        auto* px = out.ptr<cv::Vec3b>(y);
        for (int x = 0; x < ids.cols; ++x) px[x] = instanceColor(in[x]);
    }
    return out;
}

}  // namespace proreff
