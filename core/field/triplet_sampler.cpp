#include "core/field/triplet_sampler.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <numeric>

#include "core/errors.h"

namespace proreff {
namespace {

uint64_t splitmix(uint64_t x) {
    x += 0x9E3779B97F4A7C15ull;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
    return x ^ (x >> 31);
}

std::mt19937_64 seeded(uint64_t seed, uint64_t a, uint64_t b, uint64_t c) {
    return std::mt19937_64(splitmix(splitmix(splitmix(splitmix(seed) ^ a) ^ b) ^ c));
}

constexpr uint64_t kSaltOrder = 0x6f72646572ull;     // "order"
constexpr uint64_t kSaltView = 0x76696577ull;        // "view"
constexpr uint64_t kSaltSubset = 0x737562736574ull;  // "subset"

}  // namespace

Eigen::Matrix3f uniformRotation(std::mt19937_64& rng) {
    std::normal_distribution<double> gauss(0.0, 1.0);
    Eigen::Quaterniond q;
    do {
        q = Eigen::Quaterniond(gauss(rng), gauss(rng), gauss(rng), gauss(rng));
    } while (q.norm() < 1e-6);
    return q.normalized().toRotationMatrix().cast<float>();
}

TripletSampler::TripletSampler(std::vector<std::shared_ptr<const StoredFeatureCloud>> clouds,
                               TripletSamplerOptions options)
    : clouds_(std::move(clouds)), options_(options) {
    if (options_.points < 1)
        throw UsageError("points per viewpoint must be positive, got " +
                         std::to_string(options_.points));
    if (!(options_.jitter >= 0.f))
        throw UsageError("jitter must be non-negative, got " + std::to_string(options_.jitter));
    for (size_t c = 0; c < clouds_.size(); ++c) {
        const StoredFeatureCloud& cloud = *clouds_[c];
        if (c == 0) dim_ = cloud.dim();
        if (cloud.dim() != dim_) {
            throw UsageError("feature clouds disagree on the embedding size: " +
                             std::to_string(dim_) + " and " + std::to_string(cloud.dim()));
        }
        std::vector<std::vector<uint32_t>> byView(cloud.meta().viewpoints.size());
        const auto vp = cloud.viewpoints();
        for (size_t i = 0; i < vp.size(); ++i) byView[size_t(vp[i])].push_back(uint32_t(i));
        for (size_t v = 0; v < byView.size(); ++v) {
            if (byView[v].empty()) continue;
            viewpoints_.push_back({int(c), int(v)});
            members_.push_back(std::move(byView[v]));
        }
    }
}

size_t TripletSampler::tripletCount(size_t k) const {
    const size_t n = std::min(members_[k].size(), size_t(options_.points));
    return n * n;
}

std::vector<size_t> TripletSampler::subset(int count, uint64_t salt) const {
    std::vector<size_t> all(viewpoints_.size());
    std::iota(all.begin(), all.end(), size_t(0));
    if (count <= 0 || size_t(count) >= all.size()) return all;
    auto rng = seeded(options_.seed, kSaltSubset, salt, 0);
    std::shuffle(all.begin(), all.end(), rng);
    all.resize(size_t(count));
    std::sort(all.begin(), all.end());
    return all;
}

std::vector<size_t> TripletSampler::epochOrder(const std::vector<size_t>& selection,
                                               int epoch) const {
    std::vector<size_t> order = selection;
    auto rng = seeded(options_.seed, kSaltOrder, uint64_t(epoch), 0);
    std::shuffle(order.begin(), order.end(), rng);
    return order;
}

SampledViewpoint TripletSampler::addViewpoint(TripletBatch& batch, size_t k, int epoch,
                                              bool augment) const {
    if (k >= members_.size())
        throw UsageError("viewpoint " + std::to_string(k) + " is out of range");
    const StoredFeatureCloud& cloud = *clouds_[size_t(viewpoints_[k].cloud)];
    auto rng = seeded(options_.seed, kSaltView, uint64_t(epoch), k);
    std::vector<uint32_t> pool = members_[k];
    const size_t n = std::min(pool.size(), size_t(options_.points));
    for (size_t i = 0; i < n; ++i) {  // partial Fisher-Yates: the first n are a uniform sample
        std::uniform_int_distribution<size_t> pick(i, pool.size() - 1);
        std::swap(pool[i], pool[pick(rng)]);
    }
    SampledViewpoint drawn;
    drawn.points.assign(pool.begin(), pool.begin() + long(n));
    Eigen::MatrixXf features(dim_, long(n));
    Eigen::Matrix3Xf positions(3, long(n));
    const auto pos = cloud.positions();
    for (size_t i = 0; i < n; ++i) {
        const size_t p = drawn.points[i];
        cloud.embedding(p, features.col(long(i)).data());
        positions.col(long(i)) << pos[3 * p], pos[3 * p + 1], pos[3 * p + 2];
    }
    if (!features.allFinite() || !positions.allFinite()) {
        const bool embeddings = !features.allFinite();
        throw DataError((cloud.dir() / (embeddings ? "embeddings.npy" : "positions.npy")).string(),
                        std::string("a non-finite ") + (embeddings ? "embedding" : "position") +
                            " among the points of viewpoint " +
                            cloud.meta().viewpoints[size_t(viewpoints_[k].viewpoint)]);
    }
    const long first = batch.numTriplets();
    batch.addViewpoint(features, positions);
    if (!augment) return drawn;
    auto offsets = batch.offsets.rightCols(batch.numTriplets() - first);
    if (options_.rotate) {
        drawn.rotation = uniformRotation(rng);
        offsets = drawn.rotation * offsets;
    }
    if (options_.jitter > 0.f) {
        std::normal_distribution<float> gauss(0.f, options_.jitter);
        for (long c = 0; c < offsets.cols(); ++c)
            for (int d = 0; d < 3; ++d) offsets(d, c) += gauss(rng);
    }
    return drawn;
}

}  // namespace proreff
