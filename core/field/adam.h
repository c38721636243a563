#pragma once
// Adam over one flat parameter buffer, PyTorch semantics (bias-corrected, eps added after the
// square root, no weight decay).
#include <cstddef>
#include <vector>

namespace proreff {

struct AdamOptions {
    float lr = 1e-3f;  ///< Default 1e-3, PyTorch's (also what the README's training study chose).
    float beta1 = 0.9f;
    float beta2 = 0.999f;
    float eps = 1e-8f;
};

class Adam {
  public:
    Adam(std::size_t size, AdamOptions options = {});

    /// One update of params (size() floats) with grad. Increments step().
    void step(float* params, const float* grad);

    std::size_t size() const { return m_.size(); }
    long stepCount() const { return step_; }
    /// Restores the step count of a checkpoint (the next step() uses count + 1).
    void setStepCount(long count) { step_ = count; }
    AdamOptions& options() { return options_; }
    /// First and second moment estimates (for checkpoints).
    std::vector<float>& firstMoment() { return m_; }
    std::vector<float>& secondMoment() { return v_; }
    const std::vector<float>& firstMoment() const { return m_; }
    const std::vector<float>& secondMoment() const { return v_; }

  private:
    AdamOptions options_;
    std::vector<float> m_, v_;
    long step_ = 0;
};

}  // namespace proreff
