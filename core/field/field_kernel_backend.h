#pragma once
// Internal: one instruction set's build of the field kernel (field_kernel_body.inc, compiled by
// field_kernel_avx2.cpp and field_kernel_avx512.cpp) behind FieldKernel, which picks the build at
// run time (core/util/cpu_features.h). No Eigen here.
#include <cstddef>
#include <memory>

#include "core/field/field_kernel.h"

namespace proreff {

class FieldKernelBackend {
  public:
    virtual ~FieldKernelBackend() = default;
    /// FieldKernel::run.
    virtual double run(const float* field, const float* align, const TripletBatchView& batch,
                       float* fieldGrad, float* alignGrad, const TripletOutputView* out) = 0;
    virtual int threadCount() const = 0;
    virtual void setFactoredHead(bool on) = 0;
    /// The hidden layers' products in bfloat16 (the caller checks that the CPU has it).
    virtual void setBf16(bool on) = 0;
    virtual bool usesBf16() const = 0;
};

// What each build provides, declared once for both namespaces.
#define PROREFF_FIELD_KERNEL_API                                                                   \
    std::unique_ptr<FieldKernelBackend> makeFieldKernel(int embeddingDim, int threads, int chunk); \
    void fieldPredict(int embeddingDim, const float* field, const float* q, int n,                 \
                      const float* offsets, float* mu, float* var);                                \
    void adamUpdate(float* params, const float* grad, float* m, float* v, std::size_t n, float lr, \
                    float beta1, float beta2, float eps, long step);                               \
    float varianceFromLogit(float s);
namespace field_avx2 {
PROREFF_FIELD_KERNEL_API
}
namespace field_avx512 {
PROREFF_FIELD_KERNEL_API
}
#undef PROREFF_FIELD_KERNEL_API

}  // namespace proreff
