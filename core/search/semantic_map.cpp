#include "core/search/semantic_map.h"

#include "core/search/floor_grounds.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "core/errors.h"
#include "core/io/float16.h"
#include "core/io/half_rows.h"
#include "core/util/parallel.h"

namespace proreff {
namespace {

constexpr int kKeyBits = 21;
constexpr int64_t kKeyOffset = int64_t(1) << (kKeyBits - 1);

uint64_t packKey(int64_t x, int64_t y, int64_t z) {
    const uint64_t mask = (uint64_t(1) << kKeyBits) - 1;
    return (uint64_t(x + kKeyOffset) & mask) | ((uint64_t(y + kKeyOffset) & mask) << kKeyBits) |
           ((uint64_t(z + kKeyOffset) & mask) << (2 * kKeyBits));
}

/// Clamped to +-2^30 (NaN to -2^30): a huge coordinate is a far cell, never an overflowing cast,
/// and the index fits the int of a cell key.
int64_t cellIndexOf(double v, double size) {
    constexpr double kFar = double(int64_t(1) << 30);
    const double i = std::floor(v / size);
    return static_cast<int64_t>(i >= -kFar ? std::min(i, kFar) : -kFar);
}

double horizontalDistanceToBox(const Eigen::Vector2f& p, double x0, double y0, double size) {
    const double dx = std::max({x0 - p.x(), 0.0, p.x() - (x0 + size)});
    const double dy = std::max({y0 - p.y(), 0.0, p.y() - (y0 + size)});
    return std::sqrt(dx * dx + dy * dy);
}

}  // namespace

SemanticMap::SemanticMap(int dim, SemanticMapOptions options)
    : dim_(dim), options_(std::move(options)) {
    if (dim_ < 1) throw UsageError("semantic map: embedding width must be >= 1");
    if (!(options_.cellSize > 0)) throw UsageError("semantic map: cell size must be > 0");
    if (!(options_.voxel >= 0)) throw UsageError("semantic map: voxel size must be >= 0");
    if (!(options_.visitRadius >= 0)) throw UsageError("semantic map: visit radius must be >= 0");
    if (!(options_.cellVisitedShare >= 0 && options_.cellVisitedShare <= 1))
        throw UsageError("semantic map: cell visited share must be in [0, 1]");
    if (!std::is_sorted(options_.floorHeights.begin(), options_.floorHeights.end()))
        throw UsageError("semantic map: floor heights must be ascending");
}

int SemanticMap::floorOf(double z) const {
    return floorAtHeight(options_.floorHeights, z, options_.floorSlack);
}

Eigen::Vector3i SemanticMap::cellKey(const Eigen::Vector3f& p) const {
    const double s = options_.cellSize;
    const auto z = options_.floorHeights.empty() ? cellIndexOf(p.z(), s) : floorOf(p.z());
    return {static_cast<int>(cellIndexOf(p.x(), s)), static_cast<int>(cellIndexOf(p.y(), s)),
            static_cast<int>(z)};
}

bool SemanticMap::reaches(const Visit& v, const Eigen::Vector3f& p) const {
    if ((p.head<2>() - v.xy).squaredNorm() > options_.visitRadius * options_.visitRadius)
        return false;
    if (!options_.floorHeights.empty()) return floorOf(p.z()) == v.floor;
    return p.z() >= v.floorHeight - options_.floorSlack &&
           p.z() < v.floorHeight + options_.storeyHeight;
}

bool SemanticMap::cellInReach(const Visit& v, const Eigen::Vector3i& key) const {
    const double s = options_.cellSize;
    if (horizontalDistanceToBox(v.xy, key.x() * s, key.y() * s, s) > options_.visitRadius)
        return false;
    if (!options_.floorHeights.empty()) return key.z() == v.floor;
    const double z0 = key.z() * s, z1 = z0 + s;
    return z1 > v.floorHeight - options_.floorSlack && z0 < v.floorHeight + options_.storeyHeight;
}

int SemanticMap::cellFor(const Eigen::Vector3f& p) {
    const Eigen::Vector3i key = cellKey(p);
    const uint64_t packed = packKey(key.x(), key.y(), key.z());
    auto it = cellIndex_.find(packed);
    if (it != cellIndex_.end()) return it->second;
    MapCell c;
    c.key = key;
    const double s = options_.cellSize;
    c.center = Eigen::Vector3f(float((key.x() + 0.5) * s), float((key.y() + 0.5) * s), 0.f);
    if (options_.floorHeights.empty()) {
        c.center.z() = float((key.z() + 0.5) * s);
    } else {
        const auto& h = options_.floorHeights;
        const double ground = h[static_cast<size_t>(key.z())];
        c.center.z() = float(ground + 0.5 * options_.storeyHeight);
    }
    for (size_t v = 0; v < visits_.size(); ++v)
        if (cellInReach(visits_[v], key)) c.visits.push_back(static_cast<int>(v));
    cells_.push_back(std::move(c));
    const int index = static_cast<int>(cells_.size()) - 1;
    cellIndex_.emplace(packed, index);
    return index;
}

float SemanticMap::similarityOf(const uint16_t* half, std::vector<float>& scratch) const {
    scratch.resize(static_cast<size_t>(dim_));
    halvesToFloats(half, scratch.data(), scratch.size());
    return Eigen::Map<const Eigen::VectorXf>(scratch.data(), dim_).dot(query_);
}

void SemanticMap::refreshMax(MapCell& c) const {
    c.maxSimilarity = c.maxUnvisited = -std::numeric_limits<float>::infinity();
    c.argMax = c.argMaxUnvisited = -1;
    for (int i = 0; i < static_cast<int>(c.similarity.size()); ++i) {
        if (c.similarity[i] > c.maxSimilarity) {
            c.maxSimilarity = c.similarity[i];
            c.argMax = i;
        }
        if (!c.visited[size_t(i)] && c.similarity[i] > c.maxUnvisited) {
            c.maxUnvisited = c.similarity[i];
            c.argMaxUnvisited = i;
        }
    }
}

void SemanticMap::add(const float* positions, const uint16_t* embeddings, size_t n) {
    const auto d = static_cast<size_t>(dim_);
    for (size_t i = 0; i < n; ++i) {
        const float* p = positions + 3 * i;
        if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
            throw UsageError("semantic map: point " + std::to_string(i) +
                             " of the observation has a non-finite position");
    }
    if (const size_t bad = firstBadHalfRow(embeddings, n, d); bad < n)
        throw UsageError("semantic map: point " + std::to_string(bad) +
                         " of the observation has an embedding of zero or non-finite norm");
    const bool hasQ = hasQuery();
    std::vector<uint64_t> voxelKeys;
    if (options_.voxel > 0) {
        const double v = options_.voxel;
        voxelKeys.resize(n);
        for (size_t i = 0; i < n; ++i) {
            const float* p = positions + 3 * i;
            voxelKeys[i] =
                packKey(cellIndexOf(p[0], v), cellIndexOf(p[1], v), cellIndexOf(p[2], v));
        }
    }
    // First, in arrival order: the map point each observed point lands in. A new voxel's point
    // is numbered in its cell at once (cells and their points keep the order of arrival) and its
    // key enters the index, so a later point of the same voxel merges into it.
    std::vector<int> touched;                // cells, in order of first touch
    std::vector<std::vector<Arrival>> lists;  // per touched cell: its points, in order
    std::vector<int> sizes;                   // per touched cell: its size so far
    std::vector<int> slotOfCell(cells_.size(), -1);
    const auto slotFor = [&](int cell) {
        if (slotOfCell.size() <= size_t(cell)) slotOfCell.resize(cells_.size(), -1);
        int& slot = slotOfCell[size_t(cell)];
        if (slot < 0) {
            slot = int(touched.size());
            touched.push_back(cell);
            lists.emplace_back();
            sizes.push_back(cells_[size_t(cell)].size());
        }
        return size_t(slot);
    };
    constexpr size_t kPrefetchAhead = 8;  // lookups in flight: the voxel table misses the cache
    for (size_t i = 0; i < n; ++i) {
        MapPointRef ref;
        if (options_.voxel > 0) {
            if (i + kPrefetchAhead < n) voxelIndex_.prefetch(voxelKeys[i + kPrefetchAhead]);
            if (const MapPointRef* found = voxelIndex_.find(voxelKeys[i])) ref = *found;
        }
        if (ref.valid()) {
            lists[slotFor(ref.cell)].push_back({uint32_t(i), ref.index, false});
            continue;
        }
        const Eigen::Vector3f p(positions[3 * i], positions[3 * i + 1], positions[3 * i + 2]);
        const int cell = cellFor(p);
        const size_t slot = slotFor(cell);
        const int idx = sizes[slot]++;
        if (options_.voxel > 0) voxelIndex_.insert(voxelKeys[i], MapPointRef{cell, idx});
        lists[slot].push_back({uint32_t(i), idx, true});
        ++points_;
    }
    // Then the cells in parallel, each one's points in arrival order: the same arithmetic in the
    // same order per map point as one pass, so the same map to the bit.
    parallelFor(
        touched.size(),
        [&](size_t slot) {
            MapCell& c = cells_[size_t(touched[slot])];
            addToCell(c, lists[slot], positions, embeddings);
            ++c.version;
            if (hasQ) refreshMax(c);
        },
        n >= kParallelAddPoints ? options_.threads : 1);
    added_ += n;
}

void SemanticMap::addToCell(MapCell& c, const std::vector<Arrival>& arrivals,
                            const float* positions, const uint16_t* embeddings) const {
    const auto d = static_cast<size_t>(dim_);
    const bool hasQ = hasQuery();
    std::vector<float> x(d), old(d), scratch;
    std::vector<uint16_t> half(d);
    for (const Arrival& a : arrivals) {
        const size_t i = a.point;
        const Eigen::Vector3f p(positions[3 * i], positions[3 * i + 1], positions[3 * i + 2]);
        halvesToFloats(embeddings + i * d, x.data(), d);
        Eigen::Map<Eigen::VectorXf> xv(x.data(), dim_);
        xv.normalize();
        if (!a.fresh) {  // merge into the voxel's point
            const auto idx = static_cast<size_t>(a.index);
            uint16_t* stored = c.embeddings.data() + idx * d;
            halvesToFloats(stored, old.data(), d);
            Eigen::Map<Eigen::VectorXf> ov(old.data(), dim_);
            ov = ov * c.sumNorm[idx] + xv;
            const float norm = ov.norm();
            if (norm > 1e-6f) {
                ov /= norm;
            } else {
                ov = xv;  // the merged embeddings cancel: keep the newest direction
            }
            c.sumNorm[idx] = std::max(norm, 1e-6f);
            floatsToHalves(old.data(), stored, d);
            const float count = float(c.counts[idx]);
            Eigen::Map<Eigen::Vector3f> pos(c.positions.data() + 3 * idx);
            pos = (pos * count + p) / (count + 1.f);
            ++c.counts[idx];
            if (!c.visited[idx]) {
                const Eigen::Vector3f now = pos;
                for (int v : c.visits)
                    if (reaches(visits_[static_cast<size_t>(v)], now)) {
                        c.visited[idx] = 1;
                        ++c.visitedCount;
                        break;
                    }
            }
            if (hasQ) c.similarity[idx] = similarityOf(stored, scratch);
        } else {  // a new map point: its number was given in arrival order
            c.positions.insert(c.positions.end(), {p.x(), p.y(), p.z()});
            const size_t at = c.embeddings.size();
            floatsToHalves(x.data(), half.data(), d);  // appended without zero-filling first
            c.embeddings.append(half.data(), d);
            c.sumNorm.push_back(1.f);
            c.counts.push_back(1);
            uint8_t visited = 0;
            for (int v : c.visits)
                if (reaches(visits_[static_cast<size_t>(v)], p)) {
                    visited = 1;
                    break;
                }
            c.visited.push_back(visited);
            c.visitedCount += visited;
            if (hasQ) c.similarity.push_back(similarityOf(c.embeddings.data() + at, scratch));
        }
    }
}

void SemanticMap::markVisited(const Eigen::Vector3f& viewpoint, double floorHeight) {
    const Visit visit{viewpoint.head<2>(), floorOf(floorHeight), floorHeight};
    visits_.push_back(visit);
    const int index = static_cast<int>(visits_.size()) - 1;
    for (MapCell& c : cells_) {
        if (!cellInReach(visit, c.key)) continue;
        c.visits.push_back(index);
        bool changed = false;
        for (int i = 0; i < c.size(); ++i)
            if (!c.visited[static_cast<size_t>(i)] && reaches(visit, c.position(i))) {
                c.visited[static_cast<size_t>(i)] = 1;
                ++c.visitedCount;
                changed = true;
            }
        if (changed && hasQuery()) refreshMax(c);
    }
}

void SemanticMap::setQuery(const Eigen::VectorXf& query) {
    if (query.size() != dim_)
        throw UsageError("semantic map: query has " + std::to_string(query.size()) +
                         " values, the map's embeddings " + std::to_string(dim_));
    const float norm = query.norm();
    if (!(norm > 0) || !std::isfinite(norm))
        throw UsageError("semantic map: query of zero or non-finite norm");
    query_ = query / norm;
    parallelFor(
        cells_.size(),
        [&](size_t ci) {
            MapCell& c = cells_[ci];
            std::vector<float> scratch;
            c.similarity.resize(static_cast<size_t>(c.size()));
            for (int i = 0; i < c.size(); ++i)
                c.similarity[static_cast<size_t>(i)] =
                    similarityOf(c.embeddings.data() + size_t(i) * size_t(dim_), scratch);
            refreshMax(c);
        },
        options_.threads);
}

namespace {

/// The largest of a per-cell maximum over the map, and where it is (lowest cell on ties).
std::pair<float, MapPointRef> largest(const std::vector<MapCell>& cells, float MapCell::*value,
                                      int MapCell::*at) {
    std::pair<float, MapPointRef> best{-std::numeric_limits<float>::infinity(), {}};
    for (size_t c = 0; c < cells.size(); ++c)
        if (cells[c].*at >= 0 && cells[c].*value > best.first)
            best = {cells[c].*value, {static_cast<int>(c), cells[c].*at}};
    return best;
}

}  // namespace

float SemanticMap::bestSimilarity() const {
    return largest(cells_, &MapCell::maxSimilarity, &MapCell::argMax).first;
}

MapPointRef SemanticMap::mostSimilar() const {
    return largest(cells_, &MapCell::maxSimilarity, &MapCell::argMax).second;
}

float SemanticMap::bestUnvisitedSimilarity() const {
    return largest(cells_, &MapCell::maxUnvisited, &MapCell::argMaxUnvisited).first;
}

MapPointRef SemanticMap::mostSimilarUnvisited() const {
    return largest(cells_, &MapCell::maxUnvisited, &MapCell::argMaxUnvisited).second;
}

bool SemanticMap::cellVisited(int cell) const {
    const MapCell& c = cells_.at(static_cast<size_t>(cell));
    return c.size() > 0 && c.visitedCount >= options_.cellVisitedShare * c.size();
}

size_t SemanticMap::visitedPoints() const {
    size_t n = 0;
    for (const MapCell& c : cells_) n += static_cast<size_t>(c.visitedCount);
    return n;
}

size_t SemanticMap::memoryBytes() const {
    size_t bytes = cells_.capacity() * sizeof(MapCell);
    for (const MapCell& c : cells_)
        bytes += c.positions.capacity() * sizeof(float) +
                 c.embeddings.capacity() * sizeof(uint16_t) + c.sumNorm.capacity() * sizeof(float) +
                 c.counts.capacity() * sizeof(uint32_t) + c.visited.capacity() +
                 c.similarity.capacity() * sizeof(float) + c.visits.capacity() * sizeof(int);
    bytes += voxelIndex_.memoryBytes();
    // unordered_map: one bucket pointer per bucket, one heap node (next, key, value) per entry
    bytes += cellIndex_.bucket_count() * sizeof(void*) + cellIndex_.size() * 32;
    return bytes;
}

void SemanticMap::embedding(MapPointRef p, float* out) const {
    const MapCell& c = cells_.at(static_cast<size_t>(p.cell));
    halvesToFloats(c.embeddings.data() + size_t(p.index) * size_t(dim_), out,
                   static_cast<size_t>(dim_));
}

}  // namespace proreff
