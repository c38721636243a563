#include "core/field/field_trainer.h"

#include <string>

#include "core/errors.h"
#include "core/field/field_kernel.h"

namespace proreff {
namespace {}  // namespace

FieldTrainer::FieldTrainer(FieldModel& field, AlignModel* align, TrainerOptions options)
    : field_(field),
      align_(align),
      kernel_(std::make_unique<FieldKernel>(field.embeddingDim(), options.threads, options.chunk)),
      fieldGrad_(field.parameterCount()),
      alignGrad_(align ? align->parameterCount() : 0),
      fieldAdam_(field.parameterCount(), options.adam),
      alignAdam_(align ? align->parameterCount() : 0, options.adam) {
    kernel_->setFactoredHead(options.factoredHead);
    kernel_->setPrecision(options.precision);
    if (align && align->embeddingDim() != field.embeddingDim()) {
        throw UsageError("alignment network has embedding size " +
                         std::to_string(align->embeddingDim()) + " but the field has " +
                         std::to_string(field.embeddingDim()));
    }
}

FieldTrainer::~FieldTrainer() = default;

int FieldTrainer::threads() const {
    return kernel_->threads();
}

std::string FieldTrainer::precision() const {
    return kernel_->precision();
}

void FieldTrainer::check(const TripletBatch& batch) const {
    batch.validate();
    if (batch.dim() != field_.embeddingDim()) {
        throw UsageError("triplet batch has embedding size " + std::to_string(batch.dim()) +
                         " but the field expects " + std::to_string(field_.embeddingDim()));
    }
}

float FieldTrainer::computeGradients(const TripletBatch& batch) {
    check(batch);
    return float(kernel_->run(field_.parameters().data(),
                              align_ ? align_->parameters().data() : nullptr, kernelView(batch),
                              fieldGrad_.data(), alignGrad_.data(), nullptr));
}

float FieldTrainer::step(const TripletBatch& batch) {
    const float loss = computeGradients(batch);
    fieldAdam_.step(field_.parameters().data(), fieldGrad_.data());
    if (align_) alignAdam_.step(align_->parameters().data(), alignGrad_.data());
    return loss;
}

float FieldTrainer::evaluate(const TripletBatch& batch, TripletOutputs* out) {
    check(batch);
    TripletOutputView o;
    if (out) {
        const int t = batch.numTriplets();
        out->mu.resize(batch.dim(), t);
        out->var.resize(t);
        out->loss.resize(t);
        out->rotation.resize(3, t);
        o = {out->mu.data(), out->var.data(), out->loss.data(), out->rotation.data()};
    }
    return float(kernel_->run(field_.parameters().data(),
                              align_ ? align_->parameters().data() : nullptr, kernelView(batch),
                              nullptr, nullptr, out ? &o : nullptr));
}

}  // namespace proreff
