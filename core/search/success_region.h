#pragma once
// Where an episode succeeds on arrival: a goal viewpoint, or one whose 360-degree spin passes the
// similarity stop test in the stop encoder's cloud: its best patch (point) similarity to the
// target's query above tau_stop (StopTest::Patch), or its best rig image's global embedding
// (ImageEmbeddings) above it (StopTest::Image). The simulator applies the test; challenges keep
// their starts outside the region and record its share of the building.
#include <Eigen/Core>
#include <span>
#include <string>
#include <vector>

#include "core/search/episode_protocol.h"
#include "core/search/search_world.h"

namespace proreff {

/// The best similarity to the target among the points of `node`'s observation in `encoder`'s
/// cloud (`similarity`: world.similarities(encoder, target)); -inf for an empty observation.
float observationBest(const SearchWorld& world, const std::string& encoder,
                      std::span<const float> similarity, int node);

/// The best cosine of the global embeddings of `node`'s rig images in `encoder`'s cloud to
/// `query` (unit; world.textQuery(encoder, target)); -inf for an observation without images.
float imageBest(const SearchWorld& world, const std::string& encoder, const Eigen::VectorXf& query,
                int node);

/// The score the stop test compares with tau_stop, for one target: observationBest (patch) or
/// imageBest (image) of a node's spin. Holds references into the world's caches.
class SpinScorer {
  public:
    /// Throws UsageError when the world has no `encoder` cloud.
    SpinScorer(const SearchWorld& world, const std::string& encoder, const std::string& target,
               StopTest test);
    float operator()(int node) const;

  private:
    const SearchWorld& world_;
    std::string encoder_;
    StopTest test_;
    std::span<const float> similarity_;       ///< patch
    const Eigen::VectorXf* query_ = nullptr;  ///< image
};

/// Per node: 1 when it is one of `goals` or its spin passes the stop test `test` for `target`
/// (SpinScorer above tauStop). Throws UsageError when the world has no `encoder` cloud.
std::vector<char> successRegion(const SearchWorld& world, const std::string& target,
                                const std::vector<int>& goals, const std::string& encoder,
                                double tauStop, StopTest test = StopTest::Patch);

}  // namespace proreff
