#include "core/torch/torch_runtime.h"

#include <ATen/Parallel.h>
#include <malloc.h>

#include <algorithm>

namespace proreff {

void configureTorchRuntime(int threads) {
    mallopt(M_MMAP_THRESHOLD, 32 << 20);
    mallopt(M_TRIM_THRESHOLD, 1 << 30);
    mallopt(M_TOP_PAD, 256 << 20);
    at::set_num_threads(std::max(1, threads));
}

}  // namespace proreff
