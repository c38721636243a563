#pragma once
// How often an encoder's text queries are fooled, measured per target category on whole
// 360-degree spins (README, "No oracle in the text query"): of the patches
// above the exploit threshold tau (and above the stop threshold tau_stop), the share that show no
// pixel of the target; and the share of viewpoints whose spin passes the stop test (some patch
// above tau_stop), with the share of those where only off-target patches pass it (a false stop).
#include <cstddef>
#include <string>
#include <vector>

#include "core/features/encoder.h"

namespace proreff {

struct ConfusionOptions {
    float tau = 0.3f;       ///< Default 0.3 (the agent's exploit threshold).
    float tauStop = 0.55f;  ///< Default 0.55 (the benchmark's stop test).
};

struct TargetConfusion {
    std::string target;
    size_t viewpoints = 0;           ///< spins of scans where the target has an instance
    size_t patches = 0;              ///< their patches
    size_t aboveTau = 0;             ///< patches with similarity > tau
    size_t aboveTauOff = 0;          ///< ... showing no pixel of the target
    size_t aboveTauLookAlike = 0;    ///< ... of those, showing a look-alike of the target
    size_t aboveStop = 0;            ///< patches with similarity > tau_stop
    size_t aboveStopOff = 0;         ///< ... showing no pixel of the target
    size_t stopViewpoints = 0;       ///< spins that pass the stop test
    size_t falseStopViewpoints = 0;  ///< ... only through off-target patches

    /// Shares in [0, 1]; 0 when the denominator is 0.
    double offShareTau() const;
    double offShareStop() const;
    double stopShare() const;
    double falseStopShare() const;  ///< of all viewpoints
    /// Adds every count of `other` (pooling targets; the name stays).
    TargetConfusion& operator+=(const TargetConfusion& other);
};

/// Streams spins one by one. Targets are normalised category names.
class ConfusionAccumulator {
  public:
    ConfusionAccumulator(const Encoder& encoder, std::vector<std::string> targets,
                         ConfusionOptions options = {});

    /// One viewpoint's spin: its images (instance image + instance table each) and their grids.
    /// `present[t]`: whether target t has an instance in the spin's scan (only those count).
    /// Throws DataError naming `source` when an image and its grid do not fit each other, or a
    /// grid's dim differs from the encoder's.
    void addSpin(const std::vector<EncoderInput>& inputs, const std::vector<PatchGrid>& grids,
                 const std::vector<bool>& present, const std::string& source);

    /// In target order.
    const std::vector<TargetConfusion>& results() const { return results_; }
    const ConfusionOptions& options() const { return options_; }

  private:
    ConfusionOptions options_;
    std::vector<std::string> families_;
    std::vector<Eigen::VectorXf> texts_;
    std::vector<TargetConfusion> results_;
};

}  // namespace proreff
