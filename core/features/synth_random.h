#pragma once
// The deterministic random numbers of the stand-in encoders: splitmix64 streams seeded by 64-bit
// FNV-1a hashes of strings, and fast pseudo-random vectors. Identical on every platform.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/util/rng.h"

namespace proreff::synth {

/// One splitmix64 step: advances `state` and returns the next 64 random bits.
inline uint64_t splitmix64(uint64_t& state) {
    uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

/// 64-bit FNV-1a of `text`, continued from `basis` (so hashes can be chained).
inline uint64_t hashString(std::string_view text, uint64_t basis = 0xCBF29CE484222325ull) {
    return hashText(text, basis);
}

/// Mixes an integer into a hash (order matters).
inline uint64_t hashCombine(uint64_t h, uint64_t value) {
    uint64_t s = h ^ (value + 0x9E3779B97F4A7C15ull + (h << 6) + (h >> 2));
    return splitmix64(s);
}

/// Fills out[0..n) with iid uniform values in [-1, 1) drawn from the stream `state` (four values
/// per 64 random bits). Their expected squared norm is n / 3.
inline void fillUniform(uint64_t& state, float* out, size_t n) {
    constexpr float kScale = 1.0f / 32768.0f;
    size_t i = 0;
    for (; i + 4 <= n; i += 4) {
        const uint64_t bits = splitmix64(state);
        out[i] = float(int16_t(uint16_t(bits))) * kScale;
        out[i + 1] = float(int16_t(uint16_t(bits >> 16))) * kScale;
        out[i + 2] = float(int16_t(uint16_t(bits >> 32))) * kScale;
        out[i + 3] = float(int16_t(uint16_t(bits >> 48))) * kScale;
    }
    if (i < n) {
        uint64_t bits = splitmix64(state);
        for (; i < n; ++i, bits >>= 16) out[i] = float(int16_t(uint16_t(bits))) * kScale;
    }
}

/// The raw form of fillUniform: out[i] * (1 / 32768) equals fillUniform's value. Writes
/// n rounded up to a multiple of 4 values.
inline void fillInt16(uint64_t& state, int16_t* out, size_t n) {
    for (size_t i = 0; i < n; i += 4) {
        const uint64_t bits = splitmix64(state);
        out[i] = int16_t(uint16_t(bits));
        out[i + 1] = int16_t(uint16_t(bits >> 16));
        out[i + 2] = int16_t(uint16_t(bits >> 32));
        out[i + 3] = int16_t(uint16_t(bits >> 48));
    }
}

/// A uniform float in [0, 1) from the stream.
inline float uniform01(uint64_t& state) {
    return float(splitmix64(state) >> 40) * 0x1.0p-24f;
}

}  // namespace proreff::synth
