#pragma once
// The ceiling of eval-field's distance D (configuration "empirical", eval_config.h): a field that
// is not learned but looked up in the train split, f(q, v) for an arbitrary query embedding q and
// offset v. The train points most like q (the `neighbours` highest cosines among a seeded pool of
// train points) stand in for q's place; at each neighbour n the field reads what n's own viewpoint
// observation holds at p_n + v (its point nearest there, if within `tolerance` metres; offsets in
// the world frame, as the fields take them); the prediction is the normalised mean of those
// embeddings over the neighbours: the train split's conditional mean direction, which a perfect
// field trained on these buildings would predict. An offset no neighbour covers gets the
// normalised mean of everything the neighbours covered for this query (the neighbours' own
// embeddings when they covered nothing), and is counted.
#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <vector>

#include "core/features/feature_store.h"

namespace proreff {

struct NeighbourFieldOptions {
    size_t pool = 400000;     ///< train points searched for neighbours (seeded sample); 0: all
    int neighbours = 16;      ///< train points that stand in for the query. Default 16.
    float tolerance = 0.25f;  ///< metres from p_n + v within which a point counts. Default 0.25.
    uint64_t seed = 1;        ///< of the pool's draw
    int threads = 2;
};

struct NeighbourPrediction {
    Eigen::MatrixXf mu;  ///< E x n unit columns, one per offset
    size_t covered = 0;  ///< offsets at least one neighbour's observation holds a point at
};

class NeighbourField {
  public:
    /// Copies the pool's embeddings (pool x E float16) and indexes every train viewpoint's
    /// points. Throws std::invalid_argument for no clouds, clouds of different E, neighbours < 1
    /// or a tolerance <= 0; DataError naming the first cloud's folder when the clouds are empty.
    NeighbourField(std::vector<std::shared_ptr<const StoredFeatureCloud>> train,
                   NeighbourFieldOptions options = {});
    ~NeighbourField();

    int dim() const { return dim_; }
    size_t poolSize() const { return pool_.size(); }
    const NeighbourFieldOptions& options() const { return options_; }

    /// f(q, v) for every column v of `offsets` (q of size E, need not be unit). Deterministic.
    /// Throws std::invalid_argument when q's size is not E.
    NeighbourPrediction predict(const Eigen::VectorXf& q, const Eigen::Matrix3Xf& offsets) const;

    /// The pool indices of the `neighbours` train points most like q, most alike first (ties:
    /// the lower pool index first).
    std::vector<size_t> nearest(const Eigen::VectorXf& q) const;

  private:
    struct PoolPoint {
        uint32_t cloud = 0, point = 0;
    };
    struct Observation;  ///< one viewpoint's points, bucketed by tolerance-sized cells
    const Observation& observationOf(const PoolPoint& p) const;

    std::vector<std::shared_ptr<const StoredFeatureCloud>> train_;
    NeighbourFieldOptions options_;
    int dim_ = 0;
    std::vector<PoolPoint> pool_;
    std::vector<uint16_t> poolRows_;  ///< pool x E float16, in pool order
    /// per cloud, per viewpoint (meta order)
    std::vector<std::vector<std::unique_ptr<Observation>>> observations_;
};

}  // namespace proreff
