#include "core/field/param_layout.h"

#include <random>

#include <cmath>

#include <algorithm>

#include "core/errors.h"

namespace proreff {
namespace {

void addLinear(std::vector<TensorSpec>& specs, const std::string& prefix, int out, int in) {
    std::size_t offset = specs.empty() ? 0 : specs.back().offset + specs.back().size;
    const auto w = static_cast<std::size_t>(out) * static_cast<std::size_t>(in);
    specs.push_back({prefix + ".weight", {out, in}, offset, w});
    specs.push_back({prefix + ".bias", {out}, offset + w, static_cast<std::size_t>(out)});
}

void checkDim(int embeddingDim) {
    if (embeddingDim < 1) {
        throw UsageError("embedding dimension must be positive, got " +
                         std::to_string(embeddingDim));
    }
}

}  // namespace

std::vector<TensorSpec> fieldTensorSpecs(int embeddingDim) {
    checkDim(embeddingDim);
    const int in = embeddingDim + 3;
    std::vector<TensorSpec> specs;
    for (int l = 0; l < kFieldDepth; ++l) {
        int fanIn = kFieldWidth;
        if (l == 0) fanIn = in;
        if (l == kFieldSkipLayer) fanIn = in + kFieldWidth;
        addLinear(specs, "layers." + std::to_string(l), kFieldWidth, fanIn);
    }
    addLinear(specs, "head", embeddingDim + 1, kFieldWidth);
    return specs;
}

std::vector<TensorSpec> alignTensorSpecs(int embeddingDim) {
    checkDim(embeddingDim);
    std::vector<TensorSpec> specs;
    addLinear(specs, "layers.0", kFieldWidth, 2 * embeddingDim + 3);
    addLinear(specs, "layers.1", kFieldWidth, kFieldWidth);
    addLinear(specs, "layers.2", 3, kFieldWidth);
    return specs;
}

std::size_t totalSize(const std::vector<TensorSpec>& specs) {
    return specs.empty() ? 0 : specs.back().offset + specs.back().size;
}

const TensorSpec& findTensor(const std::vector<TensorSpec>& specs, const std::string& name) {
    for (const auto& s : specs) {
        if (s.name == name) return s;
    }
    throw UsageError("no parameter tensor called '" + name + "'");
}

void initializeParameters(const std::vector<TensorSpec>& specs, std::vector<float>& params,
                          uint32_t seed, const std::string& outputWeight, float outputBound) {
    std::mt19937 rng(seed);
    for (const auto& s : specs) {
        float* p = params.data() + s.offset;
        if (s.shape.size() == 1) {
            std::fill(p, p + s.size, 0.f);
            continue;
        }
        const float bound =
            s.name == outputWeight ? outputBound : std::sqrt(6.f / float(s.shape[1]));
        std::uniform_real_distribution<float> u(-bound, bound);
        for (std::size_t i = 0; i < s.size; ++i) p[i] = u(rng);
    }
}

}  // namespace proreff
