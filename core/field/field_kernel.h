#pragma once
// The hot loops of the field: batched forward, cosine-NLL loss, backward and Adam, on raw
// buffers. Implemented in field_kernel_body.inc, built with -O3 -fopenmp for AVX2 + FMA and for
// AVX-512 (field_kernel_avx2.cpp, field_kernel_avx512.cpp) and picked at run time by
// field_kernel.cpp (core/util/cpu_features.h); each build uses Eigen under a private namespace so
// no Eigen code crosses into the rest of the project (different vector widths would otherwise
// break Eigen's allocator and ODR). No Eigen here.
#include <cstddef>
#include <memory>
#include <string>

namespace proreff {

/// Read-only view of a triplet batch. All matrices column-major.
struct TripletBatchView {
    int dim = 0;                     ///< E
    int numPoints = 0;               ///< P
    const float* points = nullptr;   ///< E x P embeddings that qIndex and tIndex refer to
    int numTriplets = 0;             ///< T
    const int* qIndex = nullptr;     ///< T query columns
    const int* tIndex = nullptr;     ///< T target columns
    const float* offsets = nullptr;  ///< 3 x T offsets v (before alignment)
};

/// Optional per-triplet outputs of a pass; each pointer may be null.
struct TripletOutputView {
    float* mu = nullptr;        ///< E x T, unit vectors
    float* var = nullptr;       ///< T
    float* loss = nullptr;      ///< T
    float* rotation = nullptr;  ///< 3 x T, the axis-angle from g (zeros without alignment)
};

/// Scratch memory and threads for training passes. Not thread-safe; reuse one per trainer.
class FieldKernel {
  public:
    /// threads <= 0: OpenMP's default. chunk: triplets per GEMM block (default 1024).
    FieldKernel(int embeddingDim, int threads = 0, int chunk = 1024);
    ~FieldKernel();
    FieldKernel(const FieldKernel&) = delete;
    FieldKernel& operator=(const FieldKernel&) = delete;

    /// Mean cosine NLL over the batch. `align` null: no alignment. When fieldGrad is non-null
    /// it is overwritten with d(mean loss)/d(field params), and alignGrad (if align) likewise.
    double run(const float* field, const float* align, const TripletBatchView& batch,
               float* fieldGrad, float* alignGrad, const TripletOutputView* out);

    int threads() const;
    /// The head's loss and gradient through 256 x 256 products instead of E-wide ones (the same
    /// function; float rounding differs). Passes that ask for mu compute the head in full.
    /// Default on.
    void setFactoredHead(bool on);
    /// "fp32", "bf16" (the hidden layers' 256 x 256 products in bfloat16 with float32 sums,
    /// bf16_gemm.h; UsageError where the CPU lacks AVX512-BF16) or "auto" (bf16 where the CPU
    /// has it). Default fp32.
    void setPrecision(const std::string& precision);
    /// What runs: "fp32" or "bf16".
    std::string precision() const;

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

/// mu (E x n, unit columns) and var (n) of f(q, v) for one query q and n offsets.
void fieldPredict(int embeddingDim, const float* field, const float* q, int n, const float* offsets,
                  float* mu, float* var);

/// One Adam update (PyTorch semantics, bias-corrected; step counts from 1).
void adamUpdate(float* params, const float* grad, float* m, float* v, std::size_t n, float lr,
                float beta1, float beta2, float eps, long step);

/// sigma^2 from the variance logit s: softplus(s) + 1e-4.
float varianceFromLogit(float s);

}  // namespace proreff
