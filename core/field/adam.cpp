#include "core/field/adam.h"

#include "core/field/field_kernel.h"

namespace proreff {

Adam::Adam(std::size_t size, AdamOptions options) : options_(options), m_(size), v_(size) {}

void Adam::step(float* params, const float* grad) {
    ++step_;
    adamUpdate(params, grad, m_.data(), v_.data(), m_.size(), options_.lr, options_.beta1,
               options_.beta2, options_.eps, step_);
}

}  // namespace proreff
