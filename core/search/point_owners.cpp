#include "core/search/point_owners.h"

#include <limits>
#include <string>

#include "core/errors.h"

namespace proreff {

void PointOwners::bind(const SearchWorld& world, const std::string& encoder) {
    if (world_ == &world && encoder_ == encoder) return;
    world_ = &world;
    encoder_ = encoder;
    nodesOfFloor_.clear();
    for (int n = 0; n < world.graph().nodeCount(); ++n) {
        const int f = world.floors()[size_t(n)];
        if (size_t(f) >= nodesOfFloor_.size()) nodesOfFloor_.resize(size_t(f) + 1);
        nodesOfFloor_[size_t(f)].push_back(n);
    }
    owners_.assign(world.cloud(encoder).size(), -1);
}

int PointOwners::owner(size_t point, int observer) {
    int& cached = owners_.at(point);
    if (cached >= 0) return cached;
    const auto pos = world_->cloud(encoder_).positions();
    const Eigen::Vector3d p(pos[3 * point], pos[3 * point + 1], pos[3 * point + 2]);
    // No viewpoint is nearest to a NaN or infinite position: refuse it rather than answer -1,
    // which the agents would use as an index.
    if (!p.allFinite())
        throw DataError((world_->cloud(encoder_).dir() / "positions.npy").string(),
                        "point " + std::to_string(point) + " has a non-finite position");
    double best = std::numeric_limits<double>::infinity();
    for (int n : nodesOfFloor_.at(size_t(world_->floors()[size_t(observer)]))) {
        const double d = (world_->graph().position(n) - p).squaredNorm();
        if (d < best) best = d, cached = n;
    }
    return cached;
}

}  // namespace proreff
