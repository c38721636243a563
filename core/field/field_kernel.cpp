// FieldKernel and the field's free kernels: each forwards to the build of the instruction set this
// process uses (core/util/cpu_features.h), compiled from field_kernel_body.inc.
#include "core/field/field_kernel.h"

#include "core/errors.h"
#include "core/field/bf16_gemm.h"
#include "core/field/field_kernel_backend.h"
#include "core/util/cpu_features.h"

namespace proreff {

#define PROREFF_DISPATCH(call) \
    (kernelIsa() == KernelIsa::Avx512 ? field_avx512::call : field_avx2::call)

struct FieldKernel::Impl {
    std::unique_ptr<FieldKernelBackend> backend;
};

FieldKernel::FieldKernel(int embeddingDim, int threads, int chunk) : impl_(new Impl) {
    impl_->backend = PROREFF_DISPATCH(makeFieldKernel(embeddingDim, threads, chunk));
}

FieldKernel::~FieldKernel() = default;

double FieldKernel::run(const float* field, const float* align, const TripletBatchView& batch,
                        float* fieldGrad, float* alignGrad, const TripletOutputView* out) {
    return impl_->backend->run(field, align, batch, fieldGrad, alignGrad, out);
}

int FieldKernel::threads() const {
    return impl_->backend->threadCount();
}

void FieldKernel::setFactoredHead(bool on) {
    impl_->backend->setFactoredHead(on);
}

void FieldKernel::setPrecision(const std::string& precision) {
    if (precision == "bf16" && !bf16GemmAvailable())
        throw UsageError("--precision bf16: this CPU has no AVX512-BF16 (use fp32 or auto)");
    if (precision != "bf16" && precision != "fp32" && precision != "auto")
        throw UsageError("precision must be auto, fp32 or bf16, got '" + precision + "'");
    impl_->backend->setBf16(precision == "bf16" || (precision == "auto" && bf16GemmAvailable()));
}

std::string FieldKernel::precision() const {
    return impl_->backend->usesBf16() ? "bf16" : "fp32";
}

void fieldPredict(int embeddingDim, const float* field, const float* q, int n, const float* offsets,
                  float* mu, float* var) {
    PROREFF_DISPATCH(fieldPredict(embeddingDim, field, q, n, offsets, mu, var));
}

void adamUpdate(float* params, const float* grad, float* m, float* v, std::size_t n, float lr,
                float beta1, float beta2, float eps, long step) {
    PROREFF_DISPATCH(adamUpdate(params, grad, m, v, n, lr, beta1, beta2, eps, step));
}

float varianceFromLogit(float s) {
    return PROREFF_DISPATCH(varianceFromLogit(s));
}

#undef PROREFF_DISPATCH

}  // namespace proreff
