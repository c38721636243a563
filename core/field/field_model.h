#pragma once
// The ProReFF field f(q, v) -> (mu, sigma^2): NeRF's MLP (8 x 256 ReLU, skips=[4]) on
// x = [q, v], then a linear head to E+1 values: mu (L2-normalised) and a variance logit s with
// sigma^2 = softplus(s) + 1e-4. Parameters live in one flat float buffer (param_layout.h).
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "core/field/param_layout.h"

namespace proreff {

class FieldModel {
  public:
    using RowMatrixXf = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

    /// A field for embeddings of size E (768 synth-dino, 512 synth-clip), initialised with
    /// initialize(seed). Throws UsageError when E < 1.
    explicit FieldModel(int embeddingDim, uint32_t seed = 0);

    /// He-uniform weights U(+-sqrt(6 / fan_in)), zero biases; the head's weights use
    /// U(+-1/sqrt(256)). Deterministic in the seed.
    void initialize(uint32_t seed);

    int embeddingDim() const { return dim_; }
    std::size_t parameterCount() const { return params_.size(); }
    std::vector<float>& parameters() { return params_; }
    const std::vector<float>& parameters() const { return params_; }
    const std::vector<TensorSpec>& tensors() const { return specs_; }

    /// A weight [out, in] or a bias [out] (as an out x 1 matrix) by name. Throws UsageError.
    Eigen::Map<RowMatrixXf> tensor(const std::string& name);
    Eigen::Map<const RowMatrixXf> tensor(const std::string& name) const;

    /// Reference forward of one (q, v): plain per-sample matrix-vector products. mu is a unit
    /// vector (size E); returns sigma^2.
    float forward(const float* q, const Eigen::Vector3f& v, Eigen::VectorXf& mu) const;

    /// f(q, v) for one query q (E floats) and n offsets (3 x n): mu (E x n, unit columns) and
    /// var (n). The q-part of layers 0 and 5 is computed once; offsets run in parallel.
    void predict(const float* q, const Eigen::Matrix3Xf& offsets, Eigen::MatrixXf& mu,
                 Eigen::VectorXf& var) const;

  private:
    int dim_;
    std::vector<TensorSpec> specs_;
    std::vector<float> params_;
};

}  // namespace proreff
