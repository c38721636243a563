#pragma once
// The alignment network g(q, v, q') -> r: [q, v, q'] (2E+3) -> 256 -> 256 (ReLU) -> 3, an
// axis-angle rotation applied to v by Rodrigues' formula before f sees it (training only).
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "core/field/field_model.h"
#include "core/field/param_layout.h"

namespace proreff {

class AlignModel {
  public:
    /// Throws UsageError when E < 1.
    explicit AlignModel(int embeddingDim, uint32_t seed = 1);

    /// He-uniform hidden weights, zero biases, output weights U(+-1e-4): r starts near zero
    /// (no rotation) yet every layer receives gradient.
    void initialize(uint32_t seed);

    int embeddingDim() const { return dim_; }
    std::size_t parameterCount() const { return params_.size(); }
    std::vector<float>& parameters() { return params_; }
    const std::vector<float>& parameters() const { return params_; }
    const std::vector<TensorSpec>& tensors() const { return specs_; }

    /// A weight [out, in] or a bias [out] by name. Throws UsageError.
    Eigen::Map<FieldModel::RowMatrixXf> tensor(const std::string& name);
    Eigen::Map<const FieldModel::RowMatrixXf> tensor(const std::string& name) const;

    /// Reference forward of one triplet: the axis-angle r = g(q, v, q').
    Eigen::Vector3f forward(const float* q, const Eigen::Vector3f& v, const float* target) const;

  private:
    int dim_;
    std::vector<TensorSpec> specs_;
    std::vector<float> params_;
};

/// R(r): the rotation matrix of axis-angle r (identity at r = 0).
Eigen::Matrix3f rodriguesMatrix(const Eigen::Vector3f& r);

}  // namespace proreff
