#pragma once
// The real image encoder: a TorchScript export (DINOv2, CLIP's image tower, ...) run by LibTorch.
// No torch header is included here; LibTorch stays inside core/torch/*.cpp (lib proreff_torch).
//
// Module contract. `forward(x)` takes x, a float32 [1, 3, H, W] RGB tensor, H = W = grid *
// patchSize (518 px by default), holding pixel / 255 normalised per channel by (v - mean) / std
// (ImageNet figures by default), and returns one float tensor, either
//   [1, N, E] patch tokens in row-major patch order, N = grid * grid, or N = grid * grid + 1 where
//             the first token is the CLS token (it is dropped), or
//   [1, E, grid, grid] a feature map.
// An int attribute `embed_dim` on the module, if present, gives E (torch.jit.script keeps such an
// attribute, torch.jit.trace drops it); otherwise E is probed at load by running forward on a zero
// image. Exporting DINOv2 ViT-B/14 this way, in Python:
//
//   class Patches(torch.nn.Module):
//       def __init__(self, m): super().__init__(); self.m = m
//       def forward(self, x): return self.m.forward_features(x)["x_norm_patchtokens"]
//   model = torch.hub.load("facebookresearch/dinov2", "dinov2_vitb14").eval()
//   torch.jit.trace(Patches(model), torch.zeros(1, 3, 518, 518)).save("dinov2_vitb14.pt")
#include <array>
#include <filesystem>
#include <memory>
#include <string>

#include "core/features/encoder.h"

namespace proreff {

struct TorchScriptEncoderOptions {
    int grid = 37;  ///< Patches per side of the square grid. Default 37.
    /// Input pixels per patch side; 0 finds it by running the module on a 224 px (then 518 px)
    /// zero image (the side over its output grid). Default 14 (input 518 px).
    int patchSize = 14;
    std::array<float, 3> mean{0.485f, 0.456f, 0.406f};    ///< Per RGB channel. Default ImageNet.
    std::array<float, 3> stddev{0.229f, 0.224f, 0.225f};  ///< Per RGB channel. Default ImageNet.
    /// Passed to configureTorchRuntime at load; 0 leaves the runtime as it is. Default 2.
    int threads = 2;
};

/// Loads a TorchScript module as an Encoder with a grid x grid patch grid (see the contract above).
/// encode() resizes the RGB image (CV_8UC3, any size; stretched, not cropped) to the input size,
/// runs forward without autograd and L2-normalises every patch (an all-zero patch stays zero);
/// calls from several threads are serialised. encodeText() throws UsageError.
/// Throws DataError naming the file when it is missing, is not a TorchScript archive, has no
/// forward, or forward fails or returns an unexpected shape (the message gives the shapes);
/// encode() throws the same DataErrors, and std::invalid_argument for an empty or non-CV_8UC3
/// image. Throws UsageError on options out of range (grid < 1, patchSize < 0, stddev <= 0), and
/// DataError when patchSize 0 finds no patch size (the message gives the outputs).
std::unique_ptr<Encoder> loadTorchScriptEncoder(const std::filesystem::path& modulePath,
                                                const TorchScriptEncoderOptions& options = {});

/// The factory behind the encoder spec "torchscript:PATH": loadTorchScriptEncoder with a
/// grid x grid patch grid (0: the default 37) and the patch size found from the module.
std::unique_ptr<Encoder> makeTorchScriptEncoder(const std::string& path, int grid = 0);

/// Hands makeTorchScriptEncoder to the core encoder factory's registerTorchScriptFactory
/// (core/features/encoder_factory.h), so "torchscript:PATH" specs work. Idempotent. In a tree
/// without that header it has nothing to register with and does nothing.
void registerTorchScriptEncoder();

}  // namespace proreff
