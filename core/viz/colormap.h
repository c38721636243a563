#pragma once
// Perceptual colour maps for scalar quantities (similarity heatmaps, depth): viridis (default),
// magma, turbo (a turbo-like rainbow) and coolwarm (diverging). Colours are display RGB in [0, 1].
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace proreff {

/// "viridis", "magma", "turbo", "coolwarm".
std::vector<std::string> knownColormaps();

/// The colour of t in [0, 1] (clamped; NaN maps like 0). Throws UsageError listing the known maps
/// for an unknown name.
Eigen::Vector3f colormap(const std::string& name, float t);

/// 256 entries, entry i = colormap(name, i / 255) in 8 bits (uploaded as a 1D texture).
std::array<std::array<uint8_t, 3>, 256> colormapLut(const std::string& name);

}  // namespace proreff
