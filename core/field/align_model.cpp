#include "core/field/align_model.h"

#include <cmath>
#include <random>

#include "core/field/rodrigues.h"

namespace proreff {

AlignModel::AlignModel(int embeddingDim, uint32_t seed)
    : dim_(embeddingDim), specs_(alignTensorSpecs(embeddingDim)), params_(totalSize(specs_)) {
    initialize(seed);
}

void AlignModel::initialize(uint32_t seed) {
    initializeParameters(specs_, params_, seed, "layers.2.weight", 1e-4f);
}

Eigen::Map<FieldModel::RowMatrixXf> AlignModel::tensor(const std::string& name) {
    const auto& s = findTensor(specs_, name);
    return {params_.data() + s.offset, s.shape[0], s.shape.size() > 1 ? s.shape[1] : 1};
}

Eigen::Map<const FieldModel::RowMatrixXf> AlignModel::tensor(const std::string& name) const {
    const auto& s = findTensor(specs_, name);
    return {params_.data() + s.offset, s.shape[0], s.shape.size() > 1 ? s.shape[1] : 1};
}

Eigen::Vector3f AlignModel::forward(const float* q, const Eigen::Vector3f& v,
                                    const float* target) const {
    const int E = dim_;
    Eigen::VectorXf x(2 * E + 3);
    x << Eigen::Map<const Eigen::VectorXf>(q, E), v, Eigen::Map<const Eigen::VectorXf>(target, E);
    Eigen::VectorXf h = (tensor("layers.0.weight") * x + tensor("layers.0.bias")).cwiseMax(0.f);
    h = (tensor("layers.1.weight") * h + tensor("layers.1.bias")).cwiseMax(0.f);
    return tensor("layers.2.weight") * h + tensor("layers.2.bias");
}

Eigen::Matrix3f rodriguesMatrix(const Eigen::Vector3f& r) {
    Eigen::Matrix3f m;
    for (int i = 0; i < 3; ++i) {
        const Eigen::Vector3f e = Eigen::Vector3f::Unit(i);
        Eigen::Vector3f col;
        rodriguesRotate(r.data(), e.data(), col.data());
        m.col(i) = col;
    }
    return m;
}

}  // namespace proreff
