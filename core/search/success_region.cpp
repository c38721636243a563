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

float imageBest(const SearchWorld& world, const std::string& encoder, const Eigen::VectorXf& query,
                int node) {
    const ImageEmbeddings& images = world.imageEmbeddings(encoder);
    const PointRange r = images.images(node);
    float best = -std::numeric_limits<float>::infinity();
    for (size_t i = r.begin; i < r.end; ++i)
        best = std::max(best,
                        Eigen::Map<const Eigen::VectorXf>(images.image(i), images.dim).dot(query));
    return best;
}

SpinScorer::SpinScorer(const SearchWorld& world, const std::string& encoder,
                       const std::string& target, StopTest test)
    : world_(world), encoder_(encoder), test_(test) {
    if (!world.hasEncoder(encoder))
        throw UsageError(world.scan() + ": no '" + encoder +
                         "' cloud for the similarity stop test (run proreff extract)");
    if (test == StopTest::Patch) {
        similarity_ = world.similarities(encoder, target);
    } else {
        query_ = &world.textQuery(encoder, target);
        world.imageEmbeddings(encoder);
    }
}

float SpinScorer::operator()(int node) const {
    return test_ == StopTest::Patch ? observationBest(world_, encoder_, similarity_, node)
                                    : imageBest(world_, encoder_, *query_, node);
}

std::vector<char> successRegion(const SearchWorld& world, const std::string& target,
                                const std::vector<int>& goals, const std::string& encoder,
                                double tauStop, StopTest test) {
    const SpinScorer score(world, encoder, target, test);
    const int n = world.graph().nodeCount();
    std::vector<char> region(size_t(n), 0);
    for (int g : goals) region.at(size_t(g)) = 1;
    for (int v = 0; v < n; ++v)
        if (!region[size_t(v)] && score(v) > tauStop) region[size_t(v)] = 1;
    return region;
}

}  // namespace proreff
