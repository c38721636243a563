#pragma once
// Training data as in the paper: per viewpoint, N points sampled from that viewpoint's own
// observation (the points of the stored cloud carrying its viewpoint index), all N^2 triplets
// (q_i, p_j - p_i, q_j). Augmentation: one uniformly random rotation per viewpoint applied to
// all its offsets (what the alignment network learns to undo), then a Gaussian perturbation of
// each offset. Every draw is a function of (seed, epoch, viewpoint) only, so any epoch can be
// replayed on its own (this is what makes --resume equal an uninterrupted run).
#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "core/features/feature_store.h"
#include "core/field/triplet_batch.h"

namespace proreff {

struct TripletSamplerOptions {
    int points = 200;      ///< N per viewpoint; viewpoints with fewer points use all of theirs
    float jitter = 0.02f;  ///< sigma of the perturbation of v in metres; 0 turns it off
    bool rotate = true;    ///< one random rotation per viewpoint
    uint64_t seed = 0;
};

/// A viewpoint of one of the sampler's clouds.
struct ViewpointRef {
    int cloud = 0;      ///< index into the sampler's clouds
    int viewpoint = 0;  ///< index into that cloud's meta().viewpoints
};

/// What addViewpoint drew (for tests and inspection).
struct SampledViewpoint {
    std::vector<size_t> points;                              ///< indices into the cloud
    Eigen::Matrix3f rotation = Eigen::Matrix3f::Identity();  ///< applied to every offset
};

class TripletSampler {
  public:
    /// Clouds must share one embedding size (else UsageError). Viewpoints with no points are
    /// left out. Throws UsageError when options.points < 1.
    TripletSampler(std::vector<std::shared_ptr<const StoredFeatureCloud>> clouds,
                   TripletSamplerOptions options);

    const TripletSamplerOptions& options() const { return options_; }
    int dim() const { return dim_; }
    /// Every viewpoint with points, cloud by cloud in viewpoint order.
    const std::vector<ViewpointRef>& viewpoints() const { return viewpoints_; }
    /// Points stored for viewpoints()[k].
    size_t pointCount(size_t k) const { return members_[k].size(); }
    /// Triplets addViewpoint appends for viewpoints()[k]: min(N, pointCount)^2.
    size_t tripletCount(size_t k) const;

    /// A seeded choice of `count` viewpoint indices (all when count <= 0 or >= the total), in
    /// increasing order; `salt` separates independent choices (train vs val).
    std::vector<size_t> subset(int count, uint64_t salt) const;
    /// `selection` in a shuffled order that depends only on (seed, epoch).
    std::vector<size_t> epochOrder(const std::vector<size_t>& selection, int epoch) const;

    /// Appends the N^2 triplets of viewpoints()[k] as drawn in `epoch` (same arguments, same
    /// triplets). `augment` false: no rotation or perturbation (offsets are p_j - p_i).
    SampledViewpoint addViewpoint(TripletBatch& batch, size_t k, int epoch,
                                  bool augment = true) const;

  private:
    std::vector<std::shared_ptr<const StoredFeatureCloud>> clouds_;
    TripletSamplerOptions options_;
    int dim_ = 0;
    std::vector<ViewpointRef> viewpoints_;
    std::vector<std::vector<uint32_t>> members_;
};

/// A rotation drawn uniformly from SO(3) (a normalised Gaussian quaternion).
Eigen::Matrix3f uniformRotation(std::mt19937_64& rng);

}  // namespace proreff
