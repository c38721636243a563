#pragma once
// A TorchScript "patch embedding" made and saved by a test: a stride-P convolution with seeded
// weights, whose forward is any TorchScript body over its output `y` (tests/torch checks the
// encoder against it; tests/matterport extracts real-data clouds with it).
#include <torch/script.h>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <random>
#include <string>

namespace proreff {

inline constexpr int kDim = 16;  ///< E of makePatchEmbed's default

struct PatchEmbed {
    at::Tensor weight;  // [E, channels, P, P]
    at::Tensor bias;    // [E]
};

/// Normal(0, 0.1) weights from `seed`.
inline PatchEmbed makePatchEmbed(int patch, int channels = 3, uint32_t seed = 7, int dim = kDim) {
    std::mt19937 rng(seed);
    std::normal_distribution<float> normal(0.0f, 0.1f);
    PatchEmbed pe{at::empty({dim, channels, patch, patch}), at::empty({dim})};
    float* w = pe.weight.data_ptr<float>();
    for (int64_t i = 0; i < pe.weight.numel(); ++i) w[i] = normal(rng);
    float* b = pe.bias.data_ptr<float>();
    for (int64_t i = 0; i < dim; ++i) b[i] = normal(rng);
    return pe;
}

/// Saves a module holding `pe` whose forward is `body` (TorchScript; `y` is the conv output).
inline std::filesystem::path saveModule(const std::filesystem::path& file, const PatchEmbed& pe,
                                        int patch, const std::string& body,
                                        std::optional<int64_t> embedDim = std::nullopt) {
    torch::jit::Module m("PatchEmbed");
    m.register_parameter("weight", pe.weight, false);
    m.register_parameter("bias", pe.bias, false);
    if (embedDim) m.register_attribute("embed_dim", c10::IntType::get(), *embedDim);
    const std::string p = std::to_string(patch);
    m.define(
        "def forward(self, x):\n"
        "    y = torch.conv2d(x, self.weight, self.bias, [" +
        p + ", " + p + "])\n" + body);
    m.save(file.string());
    return file;
}

/// The token layout [1, N, E] (row-major patches).
inline const std::string kTokens = "    return y.flatten(2).transpose(1, 2)\n";

}  // namespace proreff
