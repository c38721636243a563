#include "core/field/bf16_gemm.h"

#include <immintrin.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "core/util/cpu_features.h"

namespace proreff {
namespace {

uint16_t toBf16(float x) {
    uint32_t u = 0;
    std::memcpy(&u, &x, 4);
    if ((u & 0x7fffffffu) > 0x7f800000u) return uint16_t((u >> 16) | 0x40u);  // quiet NaN
    u += 0x7fffu + ((u >> 16) & 1u);
    return uint16_t(u >> 16);
}

using Block = void (*)(const uint16_t*, const uint32_t*, int, float*, std::ptrdiff_t, bool);

// RB blocks of 16 rows by CB columns: RB x CB accumulators of 16 floats stay in registers while
// the k pairs stream; each VDPBF16PS adds two products per lane.
template <int RB, int CB>
__attribute__((target("avx512f,avx512bf16"))) void block(const uint16_t* ap, const uint32_t* bp,
                                                         int k2, float* c, std::ptrdiff_t ldc,
                                                         bool accumulate) {
    __m512 s[RB][CB];
#pragma GCC unroll 4
    for (int r = 0; r < RB; ++r)
#pragma GCC unroll 4
        for (int j = 0; j < CB; ++j) s[r][j] = _mm512_setzero_ps();
    for (int p = 0; p < k2; ++p) {
        __m512bh av[RB];
#pragma GCC unroll 4
        for (int r = 0; r < RB; ++r)
            av[r] = (__m512bh)_mm512_loadu_si512(ap + (std::size_t(r) * k2 + p) * 32);
#pragma GCC unroll 4
        for (int j = 0; j < CB; ++j) {
            const __m512bh bv = (__m512bh)_mm512_set1_epi32(int(bp[std::size_t(j) * k2 + p]));
#pragma GCC unroll 4
            for (int r = 0; r < RB; ++r) s[r][j] = _mm512_dpbf16_ps(s[r][j], av[r], bv);
        }
    }
#pragma GCC unroll 4
    for (int j = 0; j < CB; ++j)
#pragma GCC unroll 4
        for (int r = 0; r < RB; ++r) {
            float* out = c + j * ldc + r * 16;
            const __m512 v = accumulate ? _mm512_add_ps(_mm512_loadu_ps(out), s[r][j]) : s[r][j];
            _mm512_storeu_ps(out, v);
        }
}

template <int RB>
constexpr Block blockFor(int cb) {
    switch (cb) {
        case 1:
            return block<RB, 1>;
        case 2:
            return block<RB, 2>;
        case 3:
            return block<RB, 3>;
        default:
            return block<RB, 4>;
    }
}

Block blockFor(int rb, int cb) {
    switch (rb) {
        case 1:
            return blockFor<1>(cb);
        case 2:
            return blockFor<2>(cb);
        case 3:
            return blockFor<3>(cb);
        default:
            return blockFor<4>(cb);
    }
}

// Packing. A goes in blocks of 16 rows: for each k pair p, the 16 rows' (k = 2p, 2p + 1) values
// interleaved (32 bfloat16); B by column, each k pair one 32-bit word (low half k = 2p). An odd
// k's last pair holds a zero. Contiguous runs of 32 values convert with VCVTNE2PS2BF16 (round to
// nearest even, as toBf16).

/// The 16 words (lo_i | hi_i << 16) of two runs of 16 floats.
__attribute__((target("avx512f,avx512bw,avx512bf16"))) inline __m512i interleave16(
    const float* lo, const float* hi) {
    const __m512i both = (__m512i)_mm512_cvtne2ps_pbh(_mm512_loadu_ps(hi), _mm512_loadu_ps(lo));
    const __m512i order =
        _mm512_set_epi16(31, 15, 30, 14, 29, 13, 28, 12, 27, 11, 26, 10, 25, 9, 24, 8, 23, 7, 22, 6,
                         21, 5, 20, 4, 19, 3, 18, 2, 17, 1, 16, 0);
    return _mm512_permutexvar_epi16(order, both);
}

/// 32 contiguous floats as 16 words of consecutive pairs.
__attribute__((target("avx512f,avx512bf16"))) inline __m512i pairs32(const float* x) {
    return (__m512i)_mm512_cvtne2ps_pbh(_mm512_loadu_ps(x + 16), _mm512_loadu_ps(x));
}

uint32_t pairOf(float lo, float hi) {
    return uint32_t(toBf16(lo)) | (uint32_t(toBf16(hi)) << 16);
}

__attribute__((target("avx512f,avx512bw,avx512bf16"))) void packA(int m, int k, StridedMatrix a,
                                                                  uint16_t* out) {
    const int k2 = (k + 1) / 2;
    const auto word = [&](int ib, int p) {
        return reinterpret_cast<uint32_t*>(out + (std::size_t(ib) * k2 + p) * 32);
    };
    for (int ib = 0; ib < m / 16; ++ib) {
        const int r0 = ib * 16;
        int p = 0;
        if (a.rowStride == 1) {  // columns contiguous: two columns make one 16-row pair
            for (; 2 * p + 1 < k; ++p)
                _mm512_storeu_si512(word(ib, p),
                                    interleave16(&a.data[r0 + (2 * p) * a.colStride],
                                                 &a.data[r0 + (2 * p + 1) * a.colStride]));
        } else if (a.colStride == 1) {  // rows contiguous: 16 pairs of a row at once
            const __m512i stride =
                _mm512_set_epi32(15 * 16, 14 * 16, 13 * 16, 12 * 16, 11 * 16, 10 * 16, 9 * 16,
                                 8 * 16, 7 * 16, 6 * 16, 5 * 16, 4 * 16, 3 * 16, 2 * 16, 16, 0);
            for (; 2 * p + 31 < k; p += 16)
                for (int r = 0; r < 16; ++r)
                    _mm512_i32scatter_epi32(word(ib, p) + r, stride,
                                            pairs32(&a.data[(r0 + r) * a.rowStride + 2 * p]), 4);
        }
        for (; p < k2; ++p)
            for (int r = 0; r < 16; ++r)
                word(ib, p)[r] =
                    pairOf(a(r0 + r, 2 * p), 2 * p + 1 < k ? a(r0 + r, 2 * p + 1) : 0.f);
    }
}

__attribute__((target("avx512f,avx512bw,avx512bf16"))) void packB(int n, int k, StridedMatrix b,
                                                                  uint32_t* out) {
    const int k2 = (k + 1) / 2;
    int j = 0;
    if (b.colStride == 1) {  // rows contiguous: two rows make the pairs of 16 columns
        const __m512i stride = _mm512_mullo_epi32(
            _mm512_set_epi32(15, 14, 13, 12, 11, 10, 9, 8, 7, 6, 5, 4, 3, 2, 1, 0),
            _mm512_set1_epi32(k2));
        for (; j + 16 <= n; j += 16)
            for (int p = 0; 2 * p + 1 < k; ++p)
                _mm512_i32scatter_epi32(out + std::size_t(j) * k2 + p, stride,
                                        interleave16(&b.data[(2 * p) * b.rowStride + j],
                                                     &b.data[(2 * p + 1) * b.rowStride + j]),
                                        4);
        if (k % 2)
            for (int jj = 0; jj < j; ++jj)
                out[std::size_t(jj) * k2 + k2 - 1] = pairOf(b(k - 1, jj), 0.f);
    }
    for (; j < n; ++j) {
        uint32_t* col = out + std::size_t(j) * k2;
        int p = 0;
        if (b.rowStride == 1)  // a column contiguous
            for (; 2 * p + 31 < k; p += 16)
                _mm512_storeu_si512(col + p, pairs32(&b.data[j * b.colStride + 2 * p]));
        for (; p < k2; ++p) col[p] = pairOf(b(2 * p, j), 2 * p + 1 < k ? b(2 * p + 1, j) : 0.f);
    }
}

}  // namespace

bool bf16GemmAvailable() {
    return cpuHasAvx512Bf16();
}

std::string bf16AutoPrecision() {
    return bf16GemmAvailable() ? "bf16" : "fp32";
}

float roundToBf16(float x) {
    const uint32_t u = uint32_t(toBf16(x)) << 16;
    float out = 0;
    std::memcpy(&out, &u, 4);
    return out;
}

void gemmBf16(int m, int n, int k, StridedMatrix a, StridedMatrix b, float* c, std::ptrdiff_t ldc,
              bool accumulate) {
    if (!bf16GemmAvailable()) throw std::logic_error("gemmBf16: this CPU has no AVX512-BF16");
    if (m % 16 != 0) throw std::invalid_argument("gemmBf16: m must be a multiple of 16");
    if (ldc < m) throw std::invalid_argument("gemmBf16: ldc < m");
    if (m == 0 || n == 0) return;
    const int k2 = (k + 1) / 2;
    thread_local std::vector<uint16_t> ap;
    thread_local std::vector<uint32_t> bp;
    ap.resize(std::size_t(m) * std::size_t(k2) * 2);
    bp.resize(std::size_t(n) * std::size_t(k2));
    packA(m, k, a, ap.data());
    packB(n, k, b, bp.data());
    for (int i0 = 0; i0 < m; i0 += 64) {
        const int rb = std::min(4, (m - i0) / 16);
        const uint16_t* rows = ap.data() + std::size_t(i0 / 16) * k2 * 32;
        for (int j0 = 0; j0 < n; j0 += 4) {
            const int cb = std::min(4, n - j0);
            blockFor(rb, cb)(rows, bp.data() + std::size_t(j0) * k2, k2, c + i0 + j0 * ldc, ldc,
                             accumulate);
        }
    }
}

}  // namespace proreff
