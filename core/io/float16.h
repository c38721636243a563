#pragma once
// IEEE 754 binary16 ("half") conversions. Embeddings are stored as float16 on disk and in the
// feature clouds; arithmetic is always done in float32.
#include <cstddef>
#include <cstdint>

namespace proreff {

/// Rounds to nearest even; overflow gives +-inf, NaN stays NaN, subnormals are kept.
uint16_t floatToHalf(float value);
/// Exact (every half is a float).
float halfToFloat(uint16_t half);

void floatsToHalves(const float* in, uint16_t* out, size_t n);
void halvesToFloats(const uint16_t* in, float* out, size_t n);

}  // namespace proreff
