#include "core/search/success_region.h"

#include <algorithm>
#include <limits>

#include "core/errors.h"

namespace proreff {

float observationBest(const SearchWorld& world, const std::string& encoder,
                      std::span<const float> similarity, int node) {
    const PointRange r = world.observation(encoder, node);
    float best = -std::numeric_limits<float>::infinity();
    for (size_t i = r.begin; i < r.end; ++i) best = std::max(best, similarity[i]);
    return best;
}

std::vector<char> successRegion(const SearchWorld& world, const std::string& target,
                                const std::vector<int>& goals, const std::string& encoder,
                                double tauStop) {
    if (!world.hasEncoder(encoder))
        throw UsageError(world.scan() + ": no '" + encoder +
                         "' cloud for the similarity stop test (run proreff extract)");
    const int n = world.graph().nodeCount();
    std::vector<char> region(size_t(n), 0);
    for (int g : goals) region.at(size_t(g)) = 1;
    const std::span<const float> similarity = world.similarities(encoder, target);
    for (int v = 0; v < n; ++v)
        if (!region[size_t(v)] && observationBest(world, encoder, similarity, v) > tauStop)
            region[size_t(v)] = 1;
    return region;
}

}  // namespace proreff
