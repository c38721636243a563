#pragma once
// What the CPU (and its OS) can run, checked once with cpuid and xgetbv, and which build of the
// hot kernels (the field's and clustering's, each compiled for AVX2 + FMA and for AVX-512) this
// process uses: the widest the machine runs, or the one PROREFF_KERNEL_ISA=avx2|avx512 names
// (refused at first use when the machine cannot run it), so one binary runs on every x86-64
// machine with AVX2 and tests can run both where both run.
#include <string>

namespace proreff {

enum class KernelIsa { Avx2, Avx512 };

/// AVX2 and FMA, with the OS saving the YMM state.
bool cpuHasAvx2Fma();
/// AVX-512 F, BW, DQ and VL (with AVX2 + FMA), with the OS saving the ZMM state.
bool cpuHasAvx512();
/// cpuHasAvx512() and AVX512-BF16.
bool cpuHasAvx512Bf16();

/// "avx2", "avx512".
const char* kernelIsaName(KernelIsa isa);
/// Whether this machine runs that build.
bool kernelIsaRuns(KernelIsa isa);

/// The build the kernels use now. Throws std::runtime_error naming the variable when
/// PROREFF_KERNEL_ISA names an unknown or unrunnable build, or the CPU lacks AVX2 + FMA.
KernelIsa kernelIsa();
/// Switches the build (tests compare both). Throws std::runtime_error when it cannot run here.
void setKernelIsa(KernelIsa isa);

}  // namespace proreff
