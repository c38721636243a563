#include "core/io/float16.h"

#include <cpuid.h>
#include <immintrin.h>

#include <cstring>

namespace proreff {

uint16_t floatToHalf(float value) {
    uint32_t f;
    std::memcpy(&f, &value, 4);
    const uint32_t sign = (f >> 16) & 0x8000u;
    const uint32_t absf = f & 0x7fffffffu;
    if (absf >= 0x7f800000u) {  // inf or NaN
        return static_cast<uint16_t>(sign | 0x7c00u | (absf > 0x7f800000u ? 0x200u : 0u));
    }
    if (absf >= 0x477ff000u) return static_cast<uint16_t>(sign | 0x7c00u);  // rounds to inf
    if (absf < 0x38800000u) {  // subnormal half or zero
        if (absf < 0x33000000u) return static_cast<uint16_t>(sign);
        const uint32_t exp = absf >> 23;
        const uint32_t mant = (absf & 0x7fffffu) | 0x800000u;
        const uint32_t shift = 126u - exp;  // 14..24
        uint32_t h = mant >> shift;
        const uint32_t rem = mant & ((1u << shift) - 1u);
        const uint32_t half = 1u << (shift - 1u);
        if (rem > half || (rem == half && (h & 1u))) ++h;
        return static_cast<uint16_t>(sign | h);
    }
    uint32_t h = ((absf >> 13) - (112u << 10));
    const uint32_t rem = absf & 0x1fffu;
    if (rem > 0x1000u || (rem == 0x1000u && (h & 1u))) ++h;
    return static_cast<uint16_t>(sign | h);
}

float halfToFloat(uint16_t half) {
    const uint32_t sign = (static_cast<uint32_t>(half) & 0x8000u) << 16;
    uint32_t exp = (half >> 10) & 0x1fu;
    uint32_t mant = half & 0x3ffu;
    uint32_t f;
    if (exp == 0x1f) {
        f = sign | 0x7f800000u | (mant << 13);
    } else if (exp != 0) {
        f = sign | ((exp + 112u) << 23) | (mant << 13);
    } else if (mant == 0) {
        f = sign;
    } else {  // subnormal: normalise
        exp = 113;
        while (!(mant & 0x400u)) {
            mant <<= 1;
            --exp;
        }
        f = sign | (exp << 23) | ((mant & 0x3ffu) << 13);
    }
    float out;
    std::memcpy(&out, &f, 4);
    return out;
}

namespace {

// F16C converts 8 values per instruction, with the same round-to-nearest-even as floatToHalf.
__attribute__((target("avx,f16c"))) void floatsToHalvesF16c(const float* in, uint16_t* out,
                                                            size_t n) {
    size_t i = 0;
    for (; i + 8 <= n; i += 8) {
        const __m128i h = _mm256_cvtps_ph(_mm256_loadu_ps(in + i), _MM_FROUND_TO_NEAREST_INT);
        _mm_storeu_si128(reinterpret_cast<__m128i*>(out + i), h);
    }
    for (; i < n; ++i) out[i] = floatToHalf(in[i]);
}

__attribute__((target("avx,f16c"))) void halvesToFloatsF16c(const uint16_t* in, float* out,
                                                            size_t n) {
    size_t i = 0;
    for (; i + 8 <= n; i += 8) {
        const __m128i h = _mm_loadu_si128(reinterpret_cast<const __m128i*>(in + i));
        _mm256_storeu_ps(out + i, _mm256_cvtph_ps(h));
    }
    for (; i < n; ++i) out[i] = halfToFloat(in[i]);
}

bool cpuHasF16c() {
    unsigned eax = 0, ebx = 0, ecx = 0, edx = 0;
    if (!__get_cpuid(1, &eax, &ebx, &ecx, &edx)) return false;
    return (ecx & bit_F16C) && (ecx & bit_AVX) && (ecx & bit_OSXSAVE);
}

const bool hasF16c = cpuHasF16c();

}  // namespace

void floatsToHalves(const float* in, uint16_t* out, size_t n) {
    if (hasF16c) return floatsToHalvesF16c(in, out, n);
    for (size_t i = 0; i < n; ++i) out[i] = floatToHalf(in[i]);
}

void halvesToFloats(const uint16_t* in, float* out, size_t n) {
    if (hasF16c) return halvesToFloatsF16c(in, out, n);
    for (size_t i = 0; i < n; ++i) out[i] = halfToFloat(in[i]);
}

}  // namespace proreff
