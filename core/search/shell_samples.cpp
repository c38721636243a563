#include "core/search/shell_samples.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <stdexcept>

#include "core/errors.h"
#include "core/io/float16.h"
#include "core/matterport/house_lookup.h"
#include "core/search/search_world.h"

namespace proreff {

ShellSampler::ShellSampler(int dim, ShellOptions options)
    : dim_(dim), options_(std::move(options)), rng_(options_.seed) {
    if (dim_ <= 0) throw std::invalid_argument("shell samples: the embedding width must be > 0");
    if (options_.radii.empty()) throw std::invalid_argument("shell samples: no level radius");
    for (double r : options_.radii)
        if (!(r > 0)) throw std::invalid_argument("shell samples: a level radius must be > 0");
    if (!(options_.shellWidth >= 0 && options_.shellWidth < 1))
        throw std::invalid_argument("shell samples: the shell width must lie in [0, 1)");
    if (options_.sampleCap == 0 || options_.targetPoints == 0)
        throw std::invalid_argument("shell samples: the caps must be > 0");
}

void ShellSampler::offer(Reservoir& reservoir, const uint16_t* embedding) {
    const auto dim = size_t(dim_);
    size_t slot = reservoir.seen++;
    if (slot >= options_.sampleCap) {
        slot = size_t(rng_.next() % reservoir.seen);
        if (slot >= options_.sampleCap) return;
    } else {
        reservoir.rows.resize(reservoir.rows.size() + dim);
    }
    float* row = reservoir.rows.data() + slot * dim;
    for (size_t k = 0; k < dim; ++k) row[k] = halfToFloat(embedding[k]);
}

void ShellSampler::addWorld(const SearchWorld& world, const std::string& encoder,
                            std::vector<std::string> categories) {
    const StoredFeatureCloud& cloud = world.cloud(encoder);
    if (cloud.dim() != dim_)
        throw std::invalid_argument("shell samples: the " + encoder + " cloud's width " +
                                    std::to_string(cloud.dim()) + " is not " +
                                    std::to_string(dim_));
    if (categories.empty()) categories = world.targetCategories();
    const float* positions = cloud.positions().data();
    const uint16_t* embeddings = cloud.embeddings().data();
    const size_t levels = options_.radii.size();
    std::vector<double> lo2(levels), hi2(levels);
    for (size_t l = 0; l < levels; ++l) {
        const double r = options_.radii[l], w = options_.shellWidth;
        lo2[l] = r * (1 - w) * r * (1 - w);
        hi2[l] = r * (1 + w) * r * (1 + w);
    }
    auto point = [&](size_t i) {
        return Eigen::Vector3d(positions[3 * i], positions[3 * i + 1], positions[3 * i + 2]);
    };
    std::vector<size_t> targets;
    for (int node = 0; node < world.graph().nodeCount(); ++node) {
        const PointRange range = world.observation(encoder, node);
        if (range.size() == 0) continue;
        Eigen::AlignedBox3d bounds;
        for (size_t i = range.begin; i < range.end; ++i) bounds.extend(point(i));
        for (const std::string& category : categories) {
            targets.clear();
            for (const HouseObject& o : world.objects(category)) {
                if (bounds.exteriorDistance(o.center) > o.radii.norm() + options_.boxMargin)
                    continue;
                for (size_t i = range.begin; i < range.end; ++i)
                    if (insideBox(o, point(i), options_.boxMargin)) targets.push_back(i);
            }
            if (targets.empty()) continue;
            std::sort(targets.begin(), targets.end());
            targets.erase(std::unique(targets.begin(), targets.end()), targets.end());
            CategorySamples& samples = samples_[category];
            samples.levels.resize(levels);
            samples.targets += targets.size();
            // A uniform sample of targetPoints of them (partial Fisher-Yates).
            const size_t take = std::min(targets.size(), options_.targetPoints);
            for (size_t k = 0; k < take; ++k)
                std::swap(targets[k], targets[k + size_t(rng_.next() % (targets.size() - k))]);
            for (size_t k = 0; k < take; ++k) {
                const Eigen::Vector3f t = point(targets[k]).cast<float>();
                for (size_t j = range.begin; j < range.end; ++j) {
                    const float* p = positions + 3 * j;
                    const double d2 = (Eigen::Vector3f(p[0], p[1], p[2]) - t).squaredNorm();
                    for (size_t l = 0; l < levels; ++l)
                        if (d2 >= lo2[l] && d2 <= hi2[l] && j != targets[k])
                            offer(samples.levels[l], embeddings + j * size_t(dim_));
                }
            }
        }
    }
}

std::vector<std::string> ShellSampler::categories() const {
    std::vector<std::string> out;
    for (const auto& [name, samples] : samples_) {
        bool all = !samples.levels.empty();
        for (const Reservoir& r : samples.levels) all = all && r.seen > 0;
        if (all) out.push_back(name);
    }
    return out;
}

size_t ShellSampler::pairs(const std::string& category, size_t level) const {
    const auto it = samples_.find(category);
    if (it == samples_.end() || level >= it->second.levels.size()) return 0;
    return it->second.levels[level].seen;
}

size_t ShellSampler::targetPoints(const std::string& category) const {
    const auto it = samples_.find(category);
    return it == samples_.end() ? 0 : it->second.targets;
}

ClusterSummary ShellSampler::summary(const std::string& category, size_t level,
                                     const KMeansOptions& options) const {
    const auto it = samples_.find(category);
    const size_t n = it == samples_.end() || level >= it->second.levels.size()
                         ? 0
                         : it->second.levels[level].rows.size() / size_t(dim_);
    if (n < size_t(std::max(options.k, 1)))
        throw std::invalid_argument("shell samples: " + std::to_string(n) + " embeddings of '" +
                                    category + "' at level " + std::to_string(level) +
                                    ", fewer than K = " + std::to_string(options.k));
    return summarize(it->second.levels[level].rows.data(), n, dim_, options);
}

}  // namespace proreff
