// The clustering kernel's entry points: each forwards to the build of the instruction set this
// process uses (core/util/cpu_features.h), compiled from cluster_kernel_body.inc.
#include "core/cluster/cluster_kernel.h"

#include "core/util/cpu_features.h"

namespace proreff::cluster_kernel {

#define PROREFF_CLUSTER_KERNEL_API                                                        \
    size_t normalizeRows(float* rows, size_t n, int dim);                                 \
    void dotsWithRows(const float* rows, size_t n, int dim, const float* vecs, int count, \
                      float* out);                                                        \
    void assignRows(const float* rows, size_t n, int dim, const float* centroids, int k,  \
                    int* best, float* cosine, float* angle, float* sums);                 \
    float unitAngle(const float* a, const float* b, int dim);
namespace avx2 {
PROREFF_CLUSTER_KERNEL_API
}
namespace avx512 {
PROREFF_CLUSTER_KERNEL_API
}
#undef PROREFF_CLUSTER_KERNEL_API

#define PROREFF_DISPATCH(call) (kernelIsa() == KernelIsa::Avx512 ? avx512::call : avx2::call)

size_t normalizeRows(float* rows, size_t n, int dim) {
    return PROREFF_DISPATCH(normalizeRows(rows, n, dim));
}

void dotsWithRows(const float* rows, size_t n, int dim, const float* vecs, int count, float* out) {
    PROREFF_DISPATCH(dotsWithRows(rows, n, dim, vecs, count, out));
}

void assignRows(const float* rows, size_t n, int dim, const float* centroids, int k, int* best,
                float* cosine, float* angle, float* sums) {
    PROREFF_DISPATCH(assignRows(rows, n, dim, centroids, k, best, cosine, angle, sums));
}

float unitAngle(const float* a, const float* b, int dim) {
    return PROREFF_DISPATCH(unitAngle(a, b, dim));
}

#undef PROREFF_DISPATCH

}  // namespace proreff::cluster_kernel
