#include "core/field/field_model.h"

#include <cmath>
#include <random>

#include "core/errors.h"
#include "core/field/field_kernel.h"

namespace proreff {
namespace {

using ConstMap = Eigen::Map<const FieldModel::RowMatrixXf>;

ConstMap constTensor(const std::vector<TensorSpec>& specs, const std::vector<float>& p,
                     const std::string& name) {
    const auto& s = findTensor(specs, name);
    return ConstMap(p.data() + s.offset, s.shape[0], s.shape.size() > 1 ? s.shape[1] : 1);
}

Eigen::VectorXf denseRelu(ConstMap w, ConstMap b, const Eigen::VectorXf& x, bool relu) {
    Eigen::VectorXf y = w * x + b.col(0);
    return relu ? Eigen::VectorXf(y.cwiseMax(0.f)) : y;
}

}  // namespace

FieldModel::FieldModel(int embeddingDim, uint32_t seed)
    : dim_(embeddingDim), specs_(fieldTensorSpecs(embeddingDim)), params_(totalSize(specs_)) {
    initialize(seed);
}

void FieldModel::initialize(uint32_t seed) {
    initializeParameters(specs_, params_, seed, "head.weight", 1.f / std::sqrt(float(kFieldWidth)));
}

Eigen::Map<FieldModel::RowMatrixXf> FieldModel::tensor(const std::string& name) {
    const auto& s = findTensor(specs_, name);
    return {params_.data() + s.offset, s.shape[0], s.shape.size() > 1 ? s.shape[1] : 1};
}

Eigen::Map<const FieldModel::RowMatrixXf> FieldModel::tensor(const std::string& name) const {
    return constTensor(specs_, params_, name);
}

float FieldModel::forward(const float* q, const Eigen::Vector3f& v, Eigen::VectorXf& mu) const {
    const int E = dim_;
    Eigen::VectorXf x(E + 3);
    x.head(E) = Eigen::Map<const Eigen::VectorXf>(q, E);
    x.tail(3) = v;
    Eigen::VectorXf h = x;
    for (int l = 0; l < kFieldDepth; ++l) {
        const std::string n = "layers." + std::to_string(l);
        if (l == kFieldSkipLayer) {
            Eigen::VectorXf cat(x.size() + h.size());
            cat << x, h;
            h = cat;
        }
        h = denseRelu(tensor(n + ".weight"), tensor(n + ".bias"), h, true);
    }
    const Eigen::VectorXf o = denseRelu(tensor("head.weight"), tensor("head.bias"), h, false);
    mu = o.head(E) / std::max(o.head(E).norm(), 1e-12f);
    return varianceFromLogit(o(E));
}

void FieldModel::predict(const float* q, const Eigen::Matrix3Xf& offsets, Eigen::MatrixXf& mu,
                         Eigen::VectorXf& var) const {
    const int n = int(offsets.cols());
    mu.resize(dim_, n);
    var.resize(n);
    fieldPredict(dim_, params_.data(), q, n, offsets.data(), mu.data(), var.data());
}

}  // namespace proreff
