#pragma once
// A matrix product with bfloat16 operands and float32 accumulation (AVX512-BF16's VDPBF16PS),
// for the field's 256-wide layers where the CPU has the instruction; callers keep float32
// everywhere else (master weights, activations, sums). Operands are read through strides, so
// the same routine serves W x, W^T d and d h^T; they are rounded to bfloat16 (nearest even) while
// being packed into scratch memory of the calling thread. No Eigen here.
#include <cstddef>
#include <string>

namespace proreff {

/// Whether this CPU (and its OS) runs the bfloat16 product: AVX512F and AVX512-BF16 reported by
/// cpuid, and the OS saving the ZMM state. Checked once.
bool bf16GemmAvailable();
/// "bf16" when available, else "fp32": what a kernel asked for "auto" runs.
std::string bf16AutoPrecision();

/// A strided matrix view: element (i, j) at data[i * rowStride + j * colStride].
struct StridedMatrix {
    const float* data = nullptr;
    std::ptrdiff_t rowStride = 0, colStride = 0;
    float operator()(std::ptrdiff_t i, std::ptrdiff_t j) const {
        return data[i * rowStride + j * colStride];
    }
};

/// C = A B (accumulate: C += A B) with A m x k and B k x n in bfloat16, products summed in
/// float32; C is column-major with leading dimension ldc. m must be a multiple of 16. Requires
/// bf16GemmAvailable() (else std::logic_error).
void gemmBf16(int m, int n, int k, StridedMatrix a, StridedMatrix b, float* c, std::ptrdiff_t ldc,
              bool accumulate);

/// A float rounded to the nearest bfloat16 (ties to even) and back; NaN stays NaN.
float roundToBf16(float x);

}  // namespace proreff
