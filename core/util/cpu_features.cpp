#include "core/util/cpu_features.h"

#include <cpuid.h>

#include <atomic>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>

namespace proreff {
namespace {

struct Features {
    bool avx2Fma = false, avx512 = false, avx512Bf16 = false;
};

uint64_t xcr0() {
    uint32_t lo = 0, hi = 0;
    __asm__("xgetbv" : "=a"(lo), "=d"(hi) : "c"(0));
    return (uint64_t(hi) << 32) | lo;
}

Features detect() {
    Features f;
    unsigned a = 0, b = 0, c = 0, d = 0;
    if (!__get_cpuid(1, &a, &b, &c, &d)) return f;
    const bool fma = c & (1u << 12), osxsave = c & (1u << 27), avx = c & (1u << 28);
    if (!osxsave || !avx) return f;
    const uint64_t xcr = xcr0();
    const bool ymm = (xcr & 0x6u) == 0x6u, zmm = (xcr & 0xe6u) == 0xe6u;
    unsigned b7 = 0, c7 = 0, d7 = 0, a71 = 0;
    if (!__get_cpuid_count(7, 0, &a, &b7, &c7, &d7)) return f;
    f.avx2Fma = ymm && fma && (b7 & (1u << 5));
    const bool avx512 = (b7 & (1u << 16)) && (b7 & (1u << 17)) && (b7 & (1u << 30)) &&
                        (b7 & (1u << 31));  // F, DQ, BW, VL
    f.avx512 = f.avx2Fma && zmm && avx512;
    if (__get_cpuid_count(7, 1, &a71, &b, &c, &d)) f.avx512Bf16 = f.avx512 && (a71 & (1u << 5));
    return f;
}

const Features& features() {
    static const Features f = detect();
    return f;
}

KernelIsa initialIsa() {
    const char* env = std::getenv("PROREFF_KERNEL_ISA");
    if (env && *env) {
        const std::string name = env;
        if (name != "avx2" && name != "avx512")
            throw std::runtime_error("PROREFF_KERNEL_ISA=" + name +
                                     ": unknown kernel build (known: avx2, avx512)");
        const KernelIsa isa = name == "avx2" ? KernelIsa::Avx2 : KernelIsa::Avx512;
        if (!kernelIsaRuns(isa))
            throw std::runtime_error("PROREFF_KERNEL_ISA=" + name + ": this CPU cannot run it");
        return isa;
    }
    if (cpuHasAvx512()) return KernelIsa::Avx512;
    if (cpuHasAvx2Fma()) return KernelIsa::Avx2;
    throw std::runtime_error(
        "this CPU lacks AVX2 and FMA, which the field and clustering kernels need");
}

std::atomic<int>& chosen() {
    static std::atomic<int> isa{int(initialIsa())};
    return isa;
}

}  // namespace

bool cpuHasAvx2Fma() {
    return features().avx2Fma;
}
bool cpuHasAvx512() {
    return features().avx512;
}
bool cpuHasAvx512Bf16() {
    return features().avx512Bf16;
}

const char* kernelIsaName(KernelIsa isa) {
    return isa == KernelIsa::Avx512 ? "avx512" : "avx2";
}

bool kernelIsaRuns(KernelIsa isa) {
    return isa == KernelIsa::Avx512 ? cpuHasAvx512() : cpuHasAvx2Fma();
}

KernelIsa kernelIsa() {
    return KernelIsa(chosen().load());
}

void setKernelIsa(KernelIsa isa) {
    if (!kernelIsaRuns(isa))
        throw std::runtime_error(std::string("kernel build ") + kernelIsaName(isa) +
                                 ": this CPU cannot run it");
    chosen().store(int(isa));
}

}  // namespace proreff
