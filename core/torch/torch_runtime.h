#pragma once
// Process-wide LibTorch settings measured to matter on these machines (DEPENDENCIES.md).
// No torch header is included here: core code may call this without LibTorch's compile cost.

namespace proreff {

/// Sets LibTorch's intra-op thread count (default 2; values below 1 count as 1) and the glibc
/// malloc settings that keep large tensor buffers off mmap and untrimmed:
/// M_MMAP_THRESHOLD 32 MiB, M_TRIM_THRESHOLD 1 GiB, M_TOP_PAD 256 MiB. Safe to call again.
void configureTorchRuntime(int threads = 2);

}  // namespace proreff
