#include "core/cluster/spherical_kmeans.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <string>
#include <unordered_set>

#include "core/cluster/cluster_kernel.h"
#include "core/io/float16.h"
#include "core/util/rng.h"
#include "core/util/parallel.h"

namespace proreff {
namespace {

constexpr size_t kBlockRows = 256;   // rows per kernel call (float16 rows converted per block)
constexpr size_t kChunkRows = 2048;  // rows per parallel task and per partial-sum buffer

/// Float rows from a float or float16 buffer; float16 rows are converted into scratch.
class RowReader {
  public:
    RowReader(const float* f, const uint16_t* h, int dim) : f_(f), h_(h), dim_(dim) {}

    const float* rows(size_t begin, size_t count, std::vector<float>& scratch) const {
        const size_t d = static_cast<size_t>(dim_);
        if (f_) return f_ + begin * d;
        scratch.resize(count * d);
        halvesToFloats(h_ + begin * d, scratch.data(), count * d);
        return scratch.data();
    }
    void copyRow(size_t i, float* out) const {
        const size_t d = static_cast<size_t>(dim_);
        if (f_) {
            std::copy_n(f_ + i * d, d, out);
        } else {
            halvesToFloats(h_ + i * d, out, d);
        }
    }

  private:
    const float* f_;
    const uint16_t* h_;
    int dim_;
};

[[noreturn]] void throwBadRow(size_t row) {
    throw std::invalid_argument("spherical k-means: row " + std::to_string(row) +
                                " has a zero or non-finite norm");
}

void validate(size_t n, int dim, const KMeansOptions& o) {
    if (n == 0) throw std::invalid_argument("spherical k-means: the point set is empty");
    if (dim < 1)
        throw std::invalid_argument("spherical k-means: dimension must be >= 1 (got " +
                                    std::to_string(dim) + ")");
    if (o.k < 1)
        throw std::invalid_argument("spherical k-means: K must be >= 1 (got " +
                                    std::to_string(o.k) + ")");
    if (static_cast<size_t>(o.k) > n)
        throw std::invalid_argument("spherical k-means: K = " + std::to_string(o.k) +
                                    " is larger than the number of points (" + std::to_string(n) +
                                    ")");
    if (o.maxIterations < 1)
        throw std::invalid_argument("spherical k-means: maxIterations must be >= 1");
    if (o.restarts < 1) throw std::invalid_argument("spherical k-means: restarts must be >= 1");
    if (!(o.tolerance >= 0.0 && o.tolerance < 1.0))
        throw std::invalid_argument("spherical k-means: tolerance must be in [0, 1)");
    if (o.initialCentroids.size() > 0 &&
        (o.initialCentroids.rows() != o.k || o.initialCentroids.cols() != dim))
        throw std::invalid_argument("spherical k-means: initial centroids must be K x E (" +
                                    std::to_string(o.k) + " x " + std::to_string(dim) + "), got " +
                                    std::to_string(o.initialCentroids.rows()) + " x " +
                                    std::to_string(o.initialCentroids.cols()));
}

std::vector<float> givenCentres(const Eigen::MatrixXf& c) {
    const auto k = static_cast<size_t>(c.rows()), d = static_cast<size_t>(c.cols());
    std::vector<float> out(k * d);
    for (size_t j = 0; j < k; ++j)
        for (size_t e = 0; e < d; ++e)
            out[j * d + e] = c(static_cast<Eigen::Index>(j), static_cast<Eigen::Index>(e));
    if (cluster_kernel::normalizeRows(out.data(), k, static_cast<int>(d)) < k)
        throw std::invalid_argument(
            "spherical k-means: an initial centroid has a zero or non-finite norm");
    return out;
}

/// Sorted distinct indices: all of [0, n) when m >= n, else a uniform m-subset (Floyd).
std::vector<size_t> sampleIndices(size_t n, size_t m, Rng& rng) {
    std::vector<size_t> out;
    if (m >= n) {
        out.resize(n);
        for (size_t i = 0; i < n; ++i) out[i] = i;
        return out;
    }
    std::unordered_set<size_t> chosen;
    chosen.reserve(m * 2);
    for (size_t j = n - m; j < n; ++j) {
        const size_t t = static_cast<size_t>(rng.next() % (j + 1));
        if (!chosen.insert(t).second) chosen.insert(j);
    }
    out.assign(chosen.begin(), chosen.end());
    std::sort(out.begin(), out.end());
    return out;
}

/// Storage for the clustered sample, taken from a process-wide free list and given back when
/// done: the agent clusters a few cells on every step, and a fresh multi-megabyte buffer costs
/// page faults and zeroing each time (worker threads are new on every parallel call, so a
/// thread-local buffer would not survive). At most kKeep buffers of up to kKeepFloats are kept.
class SampleStore {
  public:
    explicit SampleStore(size_t floats) {
        {
            std::lock_guard lock(mutex());
            auto& pool = free();
            if (!pool.empty()) {
                buffer_ = std::move(pool.back());
                pool.pop_back();
            }
        }
        if (buffer_.size() < floats) buffer_.resize(floats);
    }
    ~SampleStore() {
        if (buffer_.size() > kKeepFloats) return;
        std::lock_guard lock(mutex());
        if (free().size() < kKeep) free().push_back(std::move(buffer_));
    }
    SampleStore(const SampleStore&) = delete;
    SampleStore& operator=(const SampleStore&) = delete;
    float* data() { return buffer_.data(); }

  private:
    static constexpr size_t kKeepFloats = size_t{8} << 20;
    static constexpr size_t kKeep = 8;
    static std::mutex& mutex() {
        static std::mutex m;
        return m;
    }
    static std::vector<std::vector<float>>& free() {
        static std::vector<std::vector<float>> pool;
        return pool;
    }
    std::vector<float> buffer_;
};

/// Points the k-means++ seeding draws from: min(m, max(1024, 32 K)).
size_t seedRows(size_t m, int k) {
    return std::min(m, std::max<size_t>(1024, size_t{32} * static_cast<size_t>(k)));
}

size_t chunkCount(size_t n) {
    return (n + kChunkRows - 1) / kChunkRows;
}

/// Assigns rows [0, n) of reader to centroids (k x dim row-major), in parallel chunks. When
/// sums is non-empty it receives one k x dim partial sum per chunk (reduced by the caller in
/// chunk order, so results do not depend on the thread count).
void assignAll(const RowReader& reader, size_t n, int dim, const std::vector<float>& centroids,
               int k, int* best, float* cosines, float* angles, std::vector<float>* sums,
               int threads) {
    const size_t kd = static_cast<size_t>(k) * static_cast<size_t>(dim);
    const size_t chunks = chunkCount(n);
    if (sums) sums->assign(chunks * kd, 0.f);
    parallelFor(
        chunks,
        [&](size_t c) {
            thread_local std::vector<float> scratch;  // float16 rows converted per block
            const size_t end = std::min(n, (c + 1) * kChunkRows);
            for (size_t b = c * kChunkRows; b < end; b += kBlockRows) {
                const size_t count = std::min(kBlockRows, end - b);
                cluster_kernel::assignRows(
                    reader.rows(b, count, scratch), count, dim, centroids.data(), k, best + b,
                    cosines ? cosines + b : nullptr, angles ? angles + b : nullptr,
                    sums ? sums->data() + c * kd : nullptr);
            }
        },
        threads);
}

/// One index drawn with probability proportional to w (uniform when all are zero).
size_t drawWeighted(const std::vector<double>& w, double total, Rng& rng) {
    if (!(total > 0)) return static_cast<size_t>(rng.next() % w.size());
    double r = rng.uniform() * total;
    for (size_t i = 0; i < w.size(); ++i) {
        if (r < w[i]) return i;
        r -= w[i];
    }
    return w.size() - 1;
}

/// Greedy k-means++ on the unit rows of sample (m x dim): each step weighs the point farthest
/// from the chosen centres and 2 + floor(ln K) points drawn with probability proportional to
/// d, and keeps the one that lowers the sum of d the most. Returns k x dim row-major centres.
std::vector<float> seedCentres(const float* sample, size_t m, int dim, int k, Rng& rng,
                               int threads) {
    const size_t d = static_cast<size_t>(dim);
    const int trials = 3 + static_cast<int>(std::log(static_cast<double>(k)));
    std::vector<float> centres(static_cast<size_t>(k) * d);
    std::vector<float> candidates(static_cast<size_t>(trials) * d);
    std::vector<double> dist(m, std::numeric_limits<double>::infinity());
    std::vector<float> dots(m * static_cast<size_t>(trials));
    std::vector<size_t> picks(static_cast<size_t>(trials));
    double total = 0;
    for (int j = 0; j < k; ++j) {
        // The first centre is one uniform draw; later ones the best of `trials` candidates.
        const int count = j == 0 ? 1 : trials;
        for (int t = 0; t < count; ++t) {
            if (j == 0)
                picks[t] = static_cast<size_t>(rng.next() % m);
            else if (t == 0)
                picks[t] =
                    static_cast<size_t>(std::max_element(dist.begin(), dist.end()) - dist.begin());
            else
                picks[t] = drawWeighted(dist, total, rng);
            std::copy_n(sample + picks[t] * d, d, candidates.data() + static_cast<size_t>(t) * d);
        }
        parallelFor(
            chunkCount(m),
            [&](size_t ch) {
                const size_t b = ch * kChunkRows, rows = std::min(kChunkRows, m - b);
                cluster_kernel::dotsWithRows(sample + b * d, rows, dim, candidates.data(), count,
                                             dots.data() + b * count);
            },
            threads);
        int best = 0;
        double bestTotal = 0;
        for (int t = 0; t < count; ++t) {
            double sum = 0;
            for (size_t i = 0; i < m; ++i)
                sum += std::min(dist[i], std::max(0.0, 1.0 - dots[i * count + t]));
            if (t == 0 || sum < bestTotal) {
                bestTotal = sum;
                best = t;
            }
        }
        std::copy_n(candidates.data() + static_cast<size_t>(best) * d, d,
                    centres.data() + static_cast<size_t>(j) * d);
        total = 0;
        for (size_t i = 0; i < m; ++i) {
            dist[i] = std::min(dist[i], std::max(0.0, 1.0 - dots[i * count + best]));
            total += dist[i];
        }
        dist[picks[best]] = 0.0;
    }
    return centres;
}

/// Centroid update from per-chunk sums; empty or degenerate clusters are re-seeded. Returns
/// true when a cluster was re-seeded.
bool updateCentroids(const std::vector<float>& chunkSums, size_t chunks, const float* sample,
                     int dim, int k, std::vector<int>& assign, std::vector<float>& cosines,
                     std::vector<int>& sizes, std::vector<float>& centroids) {
    const size_t d = static_cast<size_t>(dim), kd = static_cast<size_t>(k) * d;
    std::vector<double> sums(kd, 0.0);
    for (size_t c = 0; c < chunks; ++c)
        for (size_t i = 0; i < kd; ++i) sums[i] += chunkSums[c * kd + i];

    bool reseeded = false;
    for (int j = 0; j < k; ++j) {
        double* s = sums.data() + static_cast<size_t>(j) * d;
        double norm2 = 0;
        for (size_t e = 0; e < d; ++e) norm2 += s[e] * s[e];
        if (sizes[j] > 0 && norm2 > 1e-24) continue;
        // Farthest point from its centroid, among clusters that keep at least one point.
        size_t far = assign.size();
        float lowest = 2.f;
        for (size_t i = 0; i < assign.size(); ++i) {
            if (sizes[assign[i]] > 1 && cosines[i] < lowest) {
                lowest = cosines[i];
                far = i;
            }
        }
        if (far == assign.size()) continue;  // fewer distinct points than clusters
        const float* x = sample + far * d;
        double* from = sums.data() + static_cast<size_t>(assign[far]) * d;
        for (size_t e = 0; e < d; ++e) {
            from[e] -= x[e];
            s[e] = x[e];
        }
        --sizes[assign[far]];
        ++sizes[j];
        assign[far] = j;
        cosines[far] = 1.f;
        reseeded = true;
    }
    for (int j = 0; j < k; ++j) {
        const double* s = sums.data() + static_cast<size_t>(j) * d;
        double norm2 = 0;
        for (size_t e = 0; e < d; ++e) norm2 += s[e] * s[e];
        if (!(norm2 > 1e-24)) continue;  // keeps its previous centroid
        const double inv = 1.0 / std::sqrt(norm2);
        float* c = centroids.data() + static_cast<size_t>(j) * d;
        for (size_t e = 0; e < d; ++e) c[e] = static_cast<float>(s[e] * inv);
    }
    return reseeded;
}

struct LloydOutcome {
    int iterations = 0;
    bool converged = false;
    double inertia = 0;           ///< sum over the sample of 1 - cos to the assigned centroid
    std::vector<int> assignment;  ///< of the sample rows to the final centroids
    std::vector<float> angles;    ///< of the sample rows to their final centroid
};

/// Lloyd iterations on the unit rows of sample (m x dim) from centroids (updated in place). The
/// loop always ends on an assignment to the final centroids; every assignment also computes the
/// exact angles, so the last one serves as the result's when the sample is the whole set.
LloydOutcome lloyd(const float* sample, size_t m, int dim, int k, const KMeansOptions& o,
                   std::vector<float>& centroids) {
    LloydOutcome out;
    std::vector<int> assign(m, -1), next(m);
    std::vector<float> cosines(m), angles(m), chunkSums;
    std::vector<int> sizes(static_cast<size_t>(k));
    const RowReader sampleReader(sample, nullptr, dim);
    const auto maxChanged = static_cast<size_t>(o.tolerance * static_cast<double>(m));
    for (;;) {
        assignAll(sampleReader, m, dim, centroids, k, next.data(), cosines.data(), angles.data(),
                  &chunkSums, o.threads);
        size_t changed = 0;
        for (size_t i = 0; i < m; ++i) changed += next[i] != assign[i];
        assign.swap(next);
        if (out.iterations > 0 && changed <= maxChanged) {
            out.converged = true;
            break;
        }
        if (out.iterations == o.maxIterations) break;
        std::fill(sizes.begin(), sizes.end(), 0);
        for (int a : assign) ++sizes[a];
        if (updateCentroids(chunkSums, chunkCount(m), sample, dim, k, assign, cosines, sizes,
                            centroids))
            std::fill(assign.begin(), assign.end(), -1);  // force another assignment
        ++out.iterations;
    }
    for (float c : cosines) out.inertia += 1.0 - static_cast<double>(c);
    out.assignment = std::move(assign);
    out.angles = std::move(angles);
    return out;
}

KMeansResult run(const RowReader& reader, size_t n, int dim, const KMeansOptions& o) {
    validate(n, dim, o);
    const size_t d = static_cast<size_t>(dim);
    const int k = o.k;
    Rng rng(o.seed);

    const size_t cap = o.sampleCap == 0 ? n : std::max(o.sampleCap, static_cast<size_t>(k));
    const std::vector<size_t> idx = sampleIndices(n, cap, rng);
    const size_t m = idx.size();
    const bool sampleIsAll = m == n;

    SampleStore store(m * d);
    float* const sample = store.data();
    for (size_t i = 0; i < m; ++i) reader.copyRow(idx[i], sample + i * d);
    const size_t bad = cluster_kernel::normalizeRows(sample, m, dim);
    if (bad < m) throwBadRow(idx[bad]);

    // Seeding runs on a smaller uniform subset of the sample that stays in cache.
    const bool seeding = o.initialCentroids.size() == 0;
    std::vector<size_t> seedIdx;
    std::vector<float> seedSet;
    if (seeding) {
        seedIdx = sampleIndices(m, seedRows(m, k), rng);
        seedSet.resize(seedIdx.size() * d);
        for (size_t i = 0; i < seedIdx.size(); ++i)
            std::copy_n(sample + seedIdx[i] * d, d, seedSet.data() + i * d);
    }

    KMeansResult r;
    r.sampled = m;
    const int runs = seeding ? o.restarts : 1;
    std::vector<float> centroids;
    double bestInertia = 0;
    for (int run = 0; run < runs; ++run) {
        std::vector<float> c =
            seeding ? seedCentres(seedSet.data(), seedIdx.size(), dim, k, rng, o.threads)
                    : givenCentres(o.initialCentroids);
        LloydOutcome out = lloyd(sample, m, dim, k, o, c);
        if (run == 0 || out.inertia < bestInertia) {
            bestInertia = out.inertia;
            centroids = std::move(c);
            r.inertia = out.inertia;
            r.iterations = out.iterations;
            r.converged = out.converged;
            r.assignment = std::move(out.assignment);
            r.angles = std::move(out.angles);
        }
    }

    r.centroids.resize(k, dim);
    for (int j = 0; j < k; ++j)
        for (int e = 0; e < dim; ++e)
            r.centroids(j, e) = centroids[static_cast<size_t>(j) * d + static_cast<size_t>(e)];

    // Every row against the final centroids, with exact angles, unless the sample's last
    // assignment already is that (the whole set was clustered) or only the sample is wanted.
    if (!sampleIsAll && o.assignAll) {
        r.assignment.resize(n);
        r.angles.resize(n);
        assignAll(reader, n, dim, centroids, k, r.assignment.data(), nullptr, r.angles.data(),
                  nullptr, o.threads);
        for (size_t i = 0; i < n; ++i)
            if (std::isnan(r.angles[i])) throwBadRow(i);
    }
    r.sizes.assign(static_cast<size_t>(k), 0);
    for (int a : r.assignment) ++r.sizes[a];
    return r;
}

}  // namespace

KMeansResult sphericalKMeans(const float* rows, size_t n, int dim, const KMeansOptions& options) {
    return run(RowReader(rows, nullptr, dim), n, dim, options);
}

KMeansResult sphericalKMeans(const uint16_t* halves, size_t n, int dim,
                             const KMeansOptions& options) {
    return run(RowReader(nullptr, halves, dim), n, dim, options);
}

KMeansResult sphericalKMeans(const Eigen::MatrixXf& columns, const KMeansOptions& options) {
    return sphericalKMeans(columns.data(), size_t(columns.cols()), int(columns.rows()), options);
}

}  // namespace proreff
