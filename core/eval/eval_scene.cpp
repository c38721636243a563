#include "core/eval/eval_scene.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include "core/errors.h"
#include "core/io/float16.h"
#include "core/util/parallel.h"

namespace proreff {
namespace {

constexpr size_t kChunk = 8192;

size_t chunks(size_t n) {
    return (n + kChunk - 1) / kChunk;
}

uint64_t splitmix(uint64_t x) {
    x += 0x9E3779B97F4A7C15ull;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
    return x ^ (x >> 31);
}

}  // namespace

std::mt19937_64 evalRng(uint64_t seed, uint64_t a, uint64_t b) {
    return std::mt19937_64(splitmix(splitmix(splitmix(seed ^ 0x6576616cull) ^ a) ^ b));
}

Eigen::VectorXf meanEmbedding(const std::vector<const StoredFeatureCloud*>& clouds, int threads) {
    if (clouds.empty()) throw DataError("mean embedding", "no feature clouds");
    const int dim = clouds.front()->dim();
    const std::string name = clouds.front()->meta().encoder + " feature clouds";
    Eigen::VectorXd total = Eigen::VectorXd::Zero(dim);
    size_t points = 0;
    for (const StoredFeatureCloud* cloud : clouds) {
        if (cloud->dim() != dim)
            throw DataError(name, "embedding sizes differ: " + std::to_string(dim) + " and " +
                                      std::to_string(cloud->dim()));
        const size_t n = cloud->size();
        const auto emb = cloud->embeddings();
        std::vector<Eigen::VectorXd> partial(chunks(n), Eigen::VectorXd::Zero(dim));
        parallelFor(
            partial.size(),
            [&](size_t c) {
                std::vector<float> row(static_cast<size_t>(dim));
                for (size_t i = c * kChunk; i < std::min(n, (c + 1) * kChunk); ++i) {
                    halvesToFloats(emb.data() + i * size_t(dim), row.data(), size_t(dim));
                    const Eigen::Map<const Eigen::VectorXf> x(row.data(), dim);
                    const float norm = x.norm();
                    if (norm > 0) partial[c] += (x / norm).cast<double>();
                }
            },
            threads);
        for (const auto& p : partial) total += p;
        points += n;
    }
    if (points == 0) throw DataError(name, "the clouds hold no points");
    const double norm = total.norm();
    if (!(norm > 0)) throw DataError(name, "the mean embedding is the zero vector");
    return (total / norm).cast<float>();
}

std::vector<float> cosinesTo(const StoredFeatureCloud& cloud, const Eigen::VectorXf& direction,
                             int threads) {
    const int dim = cloud.dim();
    if (direction.size() != dim)
        throw UsageError("cosinesTo: direction of size " + std::to_string(direction.size()) +
                         " for E=" + std::to_string(dim));
    const Eigen::VectorXf u = direction.normalized();
    const size_t n = cloud.size();
    const auto emb = cloud.embeddings();
    std::vector<float> out(n);
    parallelFor(
        chunks(n),
        [&](size_t c) {
            std::vector<float> row(static_cast<size_t>(dim));
            for (size_t i = c * kChunk; i < std::min(n, (c + 1) * kChunk); ++i) {
                halvesToFloats(emb.data() + i * size_t(dim), row.data(), size_t(dim));
                const Eigen::Map<const Eigen::VectorXf> x(row.data(), dim);
                const float norm = x.norm();
                out[i] = norm > 0 ? x.dot(u) / norm : 0.f;
            }
        },
        threads);
    return out;
}

std::vector<size_t> lowestFraction(const std::vector<float>& values, double fraction) {
    if (!(fraction > 0 && fraction <= 1))
        throw UsageError("the candidate fraction must be in (0, 1], got " +
                         std::to_string(fraction));
    const size_t count = size_t(std::ceil(fraction * double(values.size()) - 1e-9));
    std::vector<size_t> order(values.size());
    std::iota(order.begin(), order.end(), size_t(0));
    const auto less = [&](size_t a, size_t b) {
        return values[a] < values[b] || (values[a] == values[b] && a < b);
    };
    std::nth_element(order.begin(), order.begin() + long(count), order.end(), less);
    order.resize(count);
    std::sort(order.begin(), order.end());
    return order;
}

std::vector<size_t> pointsWithin(const StoredFeatureCloud& cloud, const Eigen::Vector3f& p,
                                 float radius) {
    const auto pos = cloud.positions();
    const float r2 = radius * radius;
    std::vector<size_t> out;
    for (size_t i = 0; i < cloud.size(); ++i) {
        const float dx = pos[3 * i] - p.x(), dy = pos[3 * i + 1] - p.y(),
                    dz = pos[3 * i + 2] - p.z();
        if (dx * dx + dy * dy + dz * dz <= r2) out.push_back(i);
    }
    return out;
}

Eigen::Vector3f pointPosition(const StoredFeatureCloud& cloud, size_t i) {
    const auto pos = cloud.positions();
    return {pos[3 * i], pos[3 * i + 1], pos[3 * i + 2]};
}

Eigen::MatrixXf embeddingsOf(const StoredFeatureCloud& cloud, const std::vector<size_t>& indices) {
    Eigen::MatrixXf out(cloud.dim(), long(indices.size()));
    for (size_t k = 0; k < indices.size(); ++k)
        cloud.embedding(indices[k], out.col(long(k)).data());
    return out;
}

std::vector<std::vector<size_t>> pointsByViewpoint(const StoredFeatureCloud& cloud) {
    std::vector<std::vector<size_t>> members(cloud.meta().viewpoints.size());
    const auto vp = cloud.viewpoints();
    for (size_t i = 0; i < vp.size(); ++i)
        if (vp[i] >= 0 && size_t(vp[i]) < members.size()) members[size_t(vp[i])].push_back(i);
    return members;
}

std::vector<size_t> sampleWithoutReplacement(const std::vector<size_t>& items, size_t count,
                                             std::mt19937_64& rng) {
    if (count >= items.size()) return items;
    std::vector<size_t> pos(items.size());
    std::iota(pos.begin(), pos.end(), size_t(0));
    for (size_t i = 0; i < count; ++i) {
        std::uniform_int_distribution<size_t> pick(i, pos.size() - 1);
        std::swap(pos[i], pos[pick(rng)]);
    }
    pos.resize(count);
    std::sort(pos.begin(), pos.end());
    std::vector<size_t> out(count);
    for (size_t i = 0; i < count; ++i) out[i] = items[pos[i]];
    return out;
}

Eigen::Matrix3Xf sphereOffsets(size_t n, float radius, std::mt19937_64& rng) {
    std::normal_distribution<float> gauss(0.f, 1.f);
    Eigen::Matrix3Xf out(3, long(n));
    for (size_t i = 0; i < n; ++i) {
        Eigen::Vector3f u;
        do {
            u = Eigen::Vector3f(gauss(rng), gauss(rng), gauss(rng));
        } while (u.norm() < 1e-6f);
        out.col(long(i)) = radius * u.normalized();
    }
    return out;
}

}  // namespace proreff
