#pragma once
// Named tensors inside one flat float buffer: the parameter layout of the field f and the
// alignment network g. Weights are PyTorch-style [out, in] row-major, biases [out].
#include <cstddef>
#include <string>
#include <vector>

namespace proreff {

struct TensorSpec {
    std::string name;        ///< e.g. "layers.0.weight"
    std::vector<int> shape;  ///< {out, in} for a weight, {out} for a bias
    std::size_t offset = 0;  ///< first float inside the flat buffer
    std::size_t size = 0;    ///< number of floats
};

/// Width of every hidden layer of f and g.
inline constexpr int kFieldWidth = 256;
/// Hidden layers of f (NeRF D=8).
inline constexpr int kFieldDepth = 8;
/// Index of the layer whose input is [x, h] (NeRF skips=[4]: the 6th layer, "layers.5").
inline constexpr int kFieldSkipLayer = 5;

/// The field f(q, v) for embedding size E, in buffer order:
///   layers.0.weight [256, E+3]   input x = [q (E), v (3)]
///   layers.{1..4}.weight [256, 256]
///   layers.5.weight [256, E+3+256]   input [x (E+3), h5 (256)] (NeRF's cat([input, h]) order)
///   layers.{6,7}.weight [256, 256]
///   head.weight [E+1, 256]   rows 0..E-1: mu before L2-normalisation, row E: variance logit
/// each followed by its bias ("layers.i.bias" [256], "head.bias" [E+1]).
std::vector<TensorSpec> fieldTensorSpecs(int embeddingDim);

/// The alignment network g(q, v, q') for embedding size E, in buffer order:
///   layers.0.weight [256, 2E+3]   input [q (E), v (3), q' (E)]
///   layers.1.weight [256, 256]
///   layers.2.weight [3, 256]   output: axis-angle r
/// each followed by its bias.
std::vector<TensorSpec> alignTensorSpecs(int embeddingDim);

/// Total floats of a layout.
std::size_t totalSize(const std::vector<TensorSpec>& specs);

/// Fills `params` in spec order from one std::mt19937(seed): biases zero, weights He-uniform
/// U(+-sqrt(6 / fan_in)), except the weight named `outputWeight`, U(+-outputBound).
void initializeParameters(const std::vector<TensorSpec>& specs, std::vector<float>& params,
                          uint32_t seed, const std::string& outputWeight, float outputBound);

/// The tensor called `name`. Throws UsageError when there is none.
const TensorSpec& findTensor(const std::vector<TensorSpec>& specs, const std::string& name);

}  // namespace proreff
