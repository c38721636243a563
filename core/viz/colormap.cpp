#include "core/viz/colormap.h"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>

#include "core/errors.h"

namespace proreff {

namespace {

// Each map is a list of evenly spaced control colours (24-bit hex), interpolated linearly.
struct Map {
    const char* name;
    std::vector<uint32_t> stops;
};

const std::vector<Map>& maps() {
    static const std::vector<Map> all = {
        {"viridis",
         {0x440154, 0x482878, 0x3e4a89, 0x31688e, 0x26828e, 0x1f9e89, 0x35b779, 0x6ece58, 0xb5de2b,
          0xfde725}},
        {"magma",
         {0x000004, 0x140e36, 0x3b0f70, 0x641a80, 0x8c2981, 0xb73779, 0xde4968, 0xf7705c, 0xfe9f6d,
          0xfecf92, 0xfcfdbf}},
        {"turbo",
         {0x30123b, 0x4145ab, 0x4675ed, 0x39a2fc, 0x1bcfd4, 0x24eca6, 0x61fc6c, 0xa4fc3b, 0xd1e834,
          0xf3c63a, 0xfe9b2d, 0xf36315, 0xd93806, 0xb11901, 0x7a0403}},
        {"coolwarm",
         {0x3b4cc0, 0x5977e3, 0x7b9ff9, 0x9ebeff, 0xc0d4f5, 0xdddcdc, 0xf2cbb7, 0xf7ac8e, 0xee8468,
          0xd65244, 0xb40426}},
    };
    return all;
}

const Map& findMap(const std::string& name) {
    for (const auto& m : maps()) {
        if (name == m.name) return m;
    }
    throw UsageError(
        fmt::format("unknown colour map '{}' (known: viridis, magma, turbo, coolwarm)", name));
}

Eigen::Vector3f hexColor(uint32_t c) {
    return Eigen::Vector3f(static_cast<float>((c >> 16) & 0xff),
                           static_cast<float>((c >> 8) & 0xff), static_cast<float>(c & 0xff)) /
           255.f;
}

Eigen::Vector3f sample(const Map& m, float t) {
    if (!(t >= 0.f)) t = 0.f;  // also NaN
    t = std::min(t, 1.f);
    const float x = t * static_cast<float>(m.stops.size() - 1);
    const size_t i = std::min(static_cast<size_t>(x), m.stops.size() - 2);
    const float f = x - static_cast<float>(i);
    return (1.f - f) * hexColor(m.stops[i]) + f * hexColor(m.stops[i + 1]);
}

}  // namespace

std::vector<std::string> knownColormaps() {
    std::vector<std::string> names;
    for (const auto& m : maps()) names.emplace_back(m.name);
    return names;
}

Eigen::Vector3f colormap(const std::string& name, float t) {
    return sample(findMap(name), t);
}

std::array<std::array<uint8_t, 3>, 256> colormapLut(const std::string& name) {
    const Map& m = findMap(name);
    std::array<std::array<uint8_t, 3>, 256> lut{};
    for (int i = 0; i < 256; ++i) {
        const Eigen::Vector3f c = sample(m, static_cast<float>(i) / 255.f);
        for (int k = 0; k < 3; ++k) {
            lut[i][k] = static_cast<uint8_t>(std::lround(std::clamp(c[k], 0.f, 1.f) * 255.f));
        }
    }
    return lut;
}

}  // namespace proreff
