#pragma once
// Which graph viewpoint each observed point belongs to: the nearest viewpoint (3D distance to its
// position) on the floor of the viewpoint that observed it. Shared by the map-based baselines;
// answers are cached per point while the agent stays in one world.
#include <string>
#include <vector>

#include "core/search/search_world.h"

namespace proreff {

class PointOwners {
  public:
    /// Keeps the cache when `world` and `encoder` are those of the previous bind().
    void bind(const SearchWorld& world, const std::string& encoder);
    /// The owner of point `point` (an index into the encoder's cloud) observed from `observer`.
    /// Throws DataError naming the cloud's positions.npy when the point's position is not finite.
    int owner(size_t point, int observer);

  private:
    const SearchWorld* world_ = nullptr;
    std::string encoder_;
    std::vector<std::vector<int>> nodesOfFloor_;
    std::vector<int> owners_;  ///< -1: not computed yet
};

}  // namespace proreff
