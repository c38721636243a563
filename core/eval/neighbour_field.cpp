#include "core/eval/neighbour_field.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "core/errors.h"
#include "core/features/half_dot.h"
#include "core/io/float16.h"
#include "core/util/parallel.h"

namespace proreff {

namespace {

int64_t cellKey(int64_t x, int64_t y, int64_t z) {
    // 21 bits an axis: +-1e6 cells of >= 1 mm reach far beyond any building.
    constexpr int64_t kMask = (int64_t(1) << 21) - 1;
    return ((x & kMask) << 42) | ((y & kMask) << 21) | (z & kMask);
}

}  // namespace

struct NeighbourField::Observation {
    /// (cell key, point index in the cloud), sorted by key then index
    std::vector<std::pair<int64_t, uint32_t>> cells;
};

NeighbourField::NeighbourField(std::vector<std::shared_ptr<const StoredFeatureCloud>> train,
                               NeighbourFieldOptions options)
    : train_(std::move(train)), options_(options) {
    if (train_.empty()) throw std::invalid_argument("neighbour field: no train clouds");
    if (options_.neighbours < 1) throw std::invalid_argument("neighbour field: neighbours < 1");
    if (!(options_.tolerance > 0)) throw std::invalid_argument("neighbour field: tolerance <= 0");
    dim_ = train_.front()->dim();
    size_t total = 0;
    for (const auto& c : train_) {
        if (c->dim() != dim_)
            throw std::invalid_argument("neighbour field: train clouds of different E");
        total += c->size();
    }
    if (total == 0)
        throw DataError(train_.front()->dir().string(), "the train clouds hold no points");

    // The pool: selection sampling (each point kept with probability left / remaining), so the
    // draw is uniform, in cloud order, and reads nothing but the sizes.
    const size_t want = options_.pool == 0 ? total : std::min(options_.pool, total);
    std::mt19937_64 rng(options_.seed ^ 0x6e656967686275ULL);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    size_t seen = 0;
    pool_.reserve(want);
    for (size_t c = 0; c < train_.size() && pool_.size() < want; ++c)
        for (size_t i = 0; i < train_[c]->size() && pool_.size() < want; ++i, ++seen)
            if (want == total || u(rng) * double(total - seen) < double(want - pool_.size()))
                pool_.push_back({uint32_t(c), uint32_t(i)});
    const size_t d = size_t(dim_);
    poolRows_.resize(pool_.size() * d);
    parallelFor(
        pool_.size(),
        [&](size_t k) {
            const uint16_t* row = train_[pool_[k].cloud]->embeddings().data() + pool_[k].point * d;
            std::copy(row, row + d, poolRows_.data() + k * d);
        },
        options_.threads);

    observations_.resize(train_.size());
    const float inv = 1.f / options_.tolerance;
    for (size_t c = 0; c < train_.size(); ++c) {
        const StoredFeatureCloud& cloud = *train_[c];
        std::vector<std::unique_ptr<Observation>>& obs = observations_[c];
        obs.resize(cloud.meta().viewpoints.size());
        for (auto& o : obs) o = std::make_unique<Observation>();
        const auto pos = cloud.positions();
        const auto vps = cloud.viewpoints();
        for (size_t i = 0; i < cloud.size(); ++i) {
            const int64_t x = int64_t(std::floor(pos[3 * i] * inv));
            const int64_t y = int64_t(std::floor(pos[3 * i + 1] * inv));
            const int64_t z = int64_t(std::floor(pos[3 * i + 2] * inv));
            obs[size_t(vps[i])]->cells.push_back({cellKey(x, y, z), uint32_t(i)});
        }
        for (auto& o : obs) std::sort(o->cells.begin(), o->cells.end());
    }
}

NeighbourField::~NeighbourField() = default;

const NeighbourField::Observation& NeighbourField::observationOf(const PoolPoint& p) const {
    const int32_t vp = train_[p.cloud]->viewpoints()[p.point];
    return *observations_[p.cloud][size_t(vp)];
}

std::vector<size_t> NeighbourField::nearest(const Eigen::VectorXf& q) const {
    if (q.size() != dim_)
        throw std::invalid_argument("neighbour field: the query has " + std::to_string(q.size()) +
                                    " values, the train clouds E = " + std::to_string(dim_));
    const Eigen::VectorXf unit = q.normalized();
    std::vector<float> cos(pool_.size());
    constexpr size_t kBlock = 4096;
    const size_t blocks = (pool_.size() + kBlock - 1) / kBlock;
    parallelFor(
        blocks,
        [&](size_t b) {
            const size_t first = b * kBlock, n = std::min(kBlock, pool_.size() - first);
            dotsHalf(poolRows_.data() + first * size_t(dim_), n, size_t(dim_), unit.data(),
                     cos.data() + first);
        },
        options_.threads);
    std::vector<size_t> order(pool_.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = i;
    const size_t m = std::min(order.size(), size_t(options_.neighbours));
    std::partial_sort(order.begin(), order.begin() + long(m), order.end(), [&](size_t a, size_t b) {
        return cos[a] > cos[b] || (cos[a] == cos[b] && a < b);
    });
    order.resize(m);
    return order;
}

NeighbourPrediction NeighbourField::predict(const Eigen::VectorXf& q,
                                            const Eigen::Matrix3Xf& offsets) const {
    const std::vector<size_t> near = nearest(q);
    const long n = offsets.cols();
    const size_t d = size_t(dim_);
    Eigen::MatrixXf sum = Eigen::MatrixXf::Zero(dim_, n);
    std::vector<int> hits(size_t(n), 0);
    Eigen::VectorXf all = Eigen::VectorXf::Zero(dim_), own = Eigen::VectorXf::Zero(dim_);
    std::vector<float> row(d);
    const float inv = 1.f / options_.tolerance, tol2 = options_.tolerance * options_.tolerance;
    for (size_t k : near) {
        const PoolPoint& pp = pool_[k];
        const StoredFeatureCloud& cloud = *train_[pp.cloud];
        const auto pos = cloud.positions();
        halvesToFloats(poolRows_.data() + k * d, row.data(), d);
        own += Eigen::Map<const Eigen::VectorXf>(row.data(), dim_);
        const Eigen::Vector3f at(pos[3 * pp.point], pos[3 * pp.point + 1], pos[3 * pp.point + 2]);
        const auto& cells = observationOf(pp).cells;
        for (long j = 0; j < n; ++j) {
            const Eigen::Vector3f t = at + offsets.col(j);
            const int64_t cx = int64_t(std::floor(t.x() * inv)),
                          cy = int64_t(std::floor(t.y() * inv)),
                          cz = int64_t(std::floor(t.z() * inv));
            float best = tol2;
            int64_t bestPoint = -1;
            for (int64_t dx = -1; dx <= 1; ++dx)
                for (int64_t dy = -1; dy <= 1; ++dy)
                    for (int64_t dz = -1; dz <= 1; ++dz) {
                        const int64_t key = cellKey(cx + dx, cy + dy, cz + dz);
                        auto it = std::lower_bound(cells.begin(), cells.end(),
                                                   std::pair<int64_t, uint32_t>{key, 0});
                        for (; it != cells.end() && it->first == key; ++it) {
                            const size_t i = it->second;
                            const float e =
                                (Eigen::Vector3f(pos[3 * i], pos[3 * i + 1], pos[3 * i + 2]) - t)
                                    .squaredNorm();
                            if (e < best ||
                                (e == best && (bestPoint < 0 || int64_t(i) < bestPoint))) {
                                best = e;
                                bestPoint = int64_t(i);
                            }
                        }
                    }
            if (bestPoint < 0) continue;
            halvesToFloats(cloud.embeddings().data() + size_t(bestPoint) * d, row.data(), d);
            const Eigen::Map<const Eigen::VectorXf> e(row.data(), dim_);
            sum.col(j) += e;
            all += e;
            ++hits[size_t(j)];
        }
    }
    NeighbourPrediction out;
    const Eigen::VectorXf fallback = all.squaredNorm() > 0 ? all.normalized() : own.normalized();
    out.mu.resize(dim_, n);
    for (long j = 0; j < n; ++j) {
        const bool covered = hits[size_t(j)] > 0 && sum.col(j).squaredNorm() > 0;
        out.covered += covered;
        out.mu.col(j) = covered ? Eigen::VectorXf(sum.col(j).normalized()) : fallback;
    }
    return out;
}

}  // namespace proreff
