#include "core/eval/query_dependence.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "core/cluster/spherical_kmeans.h"
#include "core/errors.h"
#include "core/eval/eval_scene.h"

namespace proreff {
namespace {

struct Box {
    Eigen::Vector3f center, axis0, axis1, axis2, radii;
    /// Distance from p to the box (0 inside).
    float distance(const Eigen::Vector3f& p) const {
        const Eigen::Vector3f d = p - center;
        const Eigen::Vector3f local(std::abs(d.dot(axis0)), std::abs(d.dot(axis1)),
                                    std::abs(d.dot(axis2)));
        return (local - radii).cwiseMax(0.f).norm();
    }
};

/// Point indices of a cloud bucketed on a grid of `cell` metres, for box neighbourhoods.
class PointGrid {
  public:
    PointGrid(const StoredFeatureCloud& cloud, float cell) : cell_(cell) {
        const auto pos = cloud.positions();
        for (size_t i = 0; i < cloud.size(); ++i)
            cells_[key(cellOf(pos[3 * i]), cellOf(pos[3 * i + 1]), cellOf(pos[3 * i + 2]))]
                .push_back(uint32_t(i));
    }
    /// Every point index in the cells overlapping [lo, hi].
    template <class F>
    void forEachIn(const Eigen::Vector3f& lo, const Eigen::Vector3f& hi, F&& f) const {
        for (int x = cellOf(lo.x()); x <= cellOf(hi.x()); ++x)
            for (int y = cellOf(lo.y()); y <= cellOf(hi.y()); ++y)
                for (int z = cellOf(lo.z()); z <= cellOf(hi.z()); ++z) {
                    const auto it = cells_.find(key(x, y, z));
                    if (it != cells_.end())
                        for (uint32_t i : it->second) f(i);
                }
    }

  private:
    int cellOf(float v) const { return int(std::floor(v / cell_)); }
    static uint64_t key(int x, int y, int z) {
        return (uint64_t(uint32_t(x) & 0x1fffff) << 42) | (uint64_t(uint32_t(y) & 0x1fffff) << 21) |
               uint64_t(uint32_t(z) & 0x1fffff);
    }
    float cell_;
    std::unordered_map<uint64_t, std::vector<uint32_t>> cells_;
};

Box boxOf(const HouseObject& o) {
    Box b;
    b.center = o.center.cast<float>();
    b.axis0 = o.axis0.cast<float>().normalized();
    b.axis1 = o.axis1.cast<float>().normalized();
    b.axis2 = b.axis0.cross(b.axis1).normalized();
    b.radii = o.radii.cast<float>();
    return b;
}

double meanPairwiseCosine(const Eigen::MatrixXf& unitColumns) {
    const Eigen::MatrixXd g = (unitColumns.transpose() * unitColumns).cast<double>();
    const double n = double(g.rows());
    return n < 2 ? 0.0 : (g.sum() - g.trace()) / (n * (n - 1));
}

/// Share of the largest of K spherical k-means clusters of the columns.
/// The K spherical k-means centroids (K x E, unit rows) of the columns.
Eigen::MatrixXf clusterCentroids(const Eigen::MatrixXf& columns, int k, uint64_t seed,
                                 int threads) {
    KMeansOptions ko;
    ko.k = std::min<int>(k, int(columns.cols()));
    ko.seed = seed;
    ko.threads = threads;
    ko.sampleCap = 0;
    return sphericalKMeans(columns, ko).centroids;
}

/// Share of the columns whose nearest centroid (largest cosine) is the most popular one.
double largestClusterShare(const Eigen::MatrixXf& columns, const Eigen::MatrixXf& centroids) {
    std::vector<size_t> count(size_t(centroids.rows()), 0);
    const Eigen::MatrixXf cos = centroids * columns;
    for (Eigen::Index j = 0; j < cos.cols(); ++j) {
        Eigen::Index best;
        cos.col(j).maxCoeff(&best);
        ++count[size_t(best)];
    }
    return double(*std::max_element(count.begin(), count.end())) / double(columns.cols());
}

RetrievalScore retrieval(const Eigen::MatrixXf& predictions, const Eigen::MatrixXf& targets) {
    RetrievalScore s;
    const auto n = predictions.cols();
    for (Eigen::Index c = 0; c < n; ++c) {
        const int rank = retrievalRank(predictions.col(c), targets, int(c));
        s.top1 += rank == 1;
        s.top5 += rank <= 5;
        s.meanRank += rank;
    }
    s.top1 /= double(n);
    s.top5 /= double(n);
    s.meanRank /= double(n);
    return s;
}

}  // namespace

int retrievalRank(const Eigen::VectorXf& prediction, const Eigen::MatrixXf& candidates, int self) {
    const Eigen::VectorXf cos = candidates.transpose() * prediction;
    int rank = 1;
    for (Eigen::Index j = 0; j < cos.size(); ++j)
        if (j != self && cos(j) >= cos(self)) ++rank;
    return rank;
}

std::vector<CategoryProbe> categoryProbes(const std::vector<EvalScene>& scenes,
                                          const std::vector<House>& houses,
                                          const std::vector<std::string>& categories,
                                          const std::map<std::string, Eigen::VectorXf>& texts,
                                          const QueryDependenceOptions& o,
                                          std::vector<std::string>* leftOut) {
    if (scenes.size() != houses.size())
        throw UsageError("categoryProbes: one house per scene is needed");
    if (scenes.empty()) throw UsageError("categoryProbes: no scenes");
    const int dim = scenes.front().cloud->dim();
    const size_t nc = categories.size();
    std::vector<Eigen::VectorXd> inside(nc, Eigen::VectorXd::Zero(dim)),
        around(nc, Eigen::VectorXd::Zero(dim));
    std::vector<CategoryProbe> probes(nc);
    std::map<std::string, size_t> index;
    for (size_t c = 0; c < nc; ++c) {
        index[categories[c]] = c;
        const auto it = texts.find(categories[c]);
        if (it == texts.end())
            throw UsageError("categoryProbes: no text query for '" + categories[c] + "'");
        if (it->second.size() != dim)
            throw UsageError("categoryProbes: the text query of '" + categories[c] +
                             "' has width " + std::to_string(it->second.size()) +
                             " but the clouds " + std::to_string(dim));
        probes[c].category = categories[c];
        probes[c].text = it->second.normalized();
    }
    std::vector<float> e(static_cast<size_t>(dim));
    std::vector<std::mt19937_64> sampler;
    for (size_t c = 0; c < nc; ++c) {
        sampler.push_back(evalRng(o.seed, 0x51, c));
        probes[c].neighbourhoodSample.resize(dim, o.offsets);
    }
    for (size_t s = 0; s < scenes.size(); ++s) {
        const StoredFeatureCloud& cloud = *scenes[s].cloud;
        if (cloud.dim() != dim)
            throw UsageError("categoryProbes: the scenes' embedding widths differ");
        const House& house = houses[s];
        std::vector<std::vector<Box>> boxes(nc);
        for (const HouseObject& obj : house.objects) {
            if (obj.category < 0 || size_t(obj.category) >= house.categories.size()) continue;
            std::string name = house.categories[size_t(obj.category)].name;
            std::replace(name.begin(), name.end(), '#', ' ');
            const auto it = index.find(name);
            if (it == index.end()) continue;
            boxes[it->second].push_back(boxOf(obj));
            ++probes[it->second].objects;
        }
        const PointGrid grid(cloud, 1.f);
        const auto pos = cloud.positions();
        // 0: untouched, 1: around, 2: inside (inside wins over around).
        std::vector<uint8_t> state(cloud.size());
        for (size_t c = 0; c < nc; ++c) {
            if (boxes[c].empty()) continue;
            std::fill(state.begin(), state.end(), 0);
            for (const Box& b : boxes[c]) {
                const float reach = b.radii.norm() + o.radius + o.margin;
                const Eigen::Vector3f r = Eigen::Vector3f::Constant(reach);
                grid.forEachIn(b.center - r, b.center + r, [&](uint32_t i) {
                    const Eigen::Vector3f p(pos[3 * i], pos[3 * i + 1], pos[3 * i + 2]);
                    const float d = b.distance(p);
                    if (d <= o.margin)
                        state[i] = 2;
                    else if (d <= o.radius && state[i] == 0)
                        state[i] = 1;
                });
            }
            for (size_t i = 0; i < cloud.size(); ++i) {
                if (!state[i]) continue;
                cloud.embedding(i, e.data());
                const Eigen::Map<const Eigen::VectorXf> v(e.data(), dim);
                if (state[i] == 2) {
                    inside[c] += v.cast<double>();
                    ++probes[c].objectPoints;
                } else {
                    around[c] += v.cast<double>();
                    // Reservoir sampling: point number m replaces a kept one with p = cap / m.
                    CategoryProbe& pc = probes[c];
                    const size_t m = ++pc.neighbourhoodPoints;
                    if (m <= size_t(o.offsets)) {
                        pc.neighbourhoodSample.col(Eigen::Index(m - 1)) = v;
                    } else {
                        const size_t j =
                            std::uniform_int_distribution<size_t>(0, m - 1)(sampler[c]);
                        if (j < size_t(o.offsets)) pc.neighbourhoodSample.col(Eigen::Index(j)) = v;
                    }
                }
            }
        }
    }
    std::vector<CategoryProbe> kept;
    for (size_t c = 0; c < nc; ++c) {
        if (probes[c].objectPoints == 0 || probes[c].neighbourhoodPoints == 0 ||
            inside[c].norm() == 0 || around[c].norm() == 0) {
            if (leftOut) leftOut->push_back(categories[c]);
            continue;
        }
        probes[c].image = inside[c].normalized().cast<float>();
        const auto sampled =
            Eigen::Index(std::min<size_t>(probes[c].neighbourhoodPoints, size_t(o.offsets)));
        probes[c].neighbourhoodSample.conservativeResize(dim, sampled);
        probes[c].neighbourhood = around[c].normalized().cast<float>();
        kept.push_back(std::move(probes[c]));
    }
    return kept;
}

SpherePredictor fieldSpherePredictor(const FieldModel& field) {
    return [&field](const Eigen::VectorXf& q, const Eigen::Matrix3Xf& offsets) {
        if (q.size() != field.embeddingDim())
            throw UsageError(
                "query dependence: the field has E=" + std::to_string(field.embeddingDim()) +
                " but the probes E=" + std::to_string(q.size()));
        Eigen::MatrixXf mu;
        Eigen::VectorXf var;
        field.predict(q.data(), offsets, mu, var);
        return mu;
    };
}

SpherePredictor echoPredictor() {
    return [](const Eigen::VectorXf& q, const Eigen::Matrix3Xf& offsets) {
        return Eigen::MatrixXf(q.replicate(1, offsets.cols()));
    };
}

SpherePredictor empiricalPredictor(const CeilingTable& table,
                                   const std::vector<CategoryProbe>& probes, float radius) {
    size_t level = 0;
    for (size_t l = 1; l < table.radii.size(); ++l)
        if (std::abs(table.radii[l] - radius) < std::abs(table.radii[level] - radius)) level = l;
    return [&table, probes, level](const Eigen::VectorXf& q, const Eigen::Matrix3Xf& offsets) {
        const CategoryProbe* probe = nullptr;
        for (const CategoryProbe& p : probes)
            if ((p.text.size() == q.size() && p.text.isApprox(q)) ||
                (p.image.size() == q.size() && p.image.isApprox(q)))
                probe = &p;
        if (!probe) throw UsageError("empirical predictor: the query is no probe's");
        const Eigen::Index n = offsets.cols();
        const auto it = table.levels.find(probe->category);
        if (it == table.levels.end()) return Eigen::MatrixXf(q.replicate(1, n));
        const ClusterSummary& s = it->second.at(level);
        double total = 0;
        for (int size : s.sizes) total += size;
        Eigen::MatrixXf out(q.size(), n);
        // Column t takes the cluster whose cumulative size share covers (t + 0.5) / n.
        size_t k = 0;
        double upTo = s.sizes.empty() ? 0 : s.sizes[0] / total;
        for (Eigen::Index t = 0; t < n; ++t) {
            const double at = (double(t) + 0.5) / double(n);
            while (at > upTo && k + 1 < s.sizes.size()) upTo += s.sizes[++k] / total;
            out.col(t) = s.centroids.row(Eigen::Index(k)).transpose();
        }
        return out;
    };
}

QueryDependenceResult queryDependence(std::vector<CategoryProbe> probes,
                                      const std::vector<NamedPredictor>& predictors,
                                      const QueryDependenceOptions& o) {
    if (probes.size() < 2) throw UsageError("query dependence needs at least 2 categories");
    const int dim = int(probes.front().text.size());
    const auto n = Eigen::Index(probes.size());
    Eigen::MatrixXf text(dim, n), image(dim, n), around(dim, n);
    for (Eigen::Index c = 0; c < n; ++c) {
        text.col(c) = probes[size_t(c)].text;
        image.col(c) = probes[size_t(c)].image;
        around.col(c) = probes[size_t(c)].neighbourhood;
    }
    QueryDependenceResult r;
    r.textPairwiseCosine = meanPairwiseCosine(text);
    r.imagePairwiseCosine = meanPairwiseCosine(image);
    r.neighbourhoodPairwiseCosine = meanPairwiseCosine(around);

    std::mt19937_64 rng = evalRng(o.seed, 0x9d, 0);
    const Eigen::Matrix3Xf offsets = sphereOffsets(size_t(o.offsets), o.radius, rng);
    Eigen::MatrixXf gtCentroids;  // the K clusters of the pooled GT neighbourhood points
    {
        Eigen::Index total = 0;
        for (const CategoryProbe& p : probes) total += p.neighbourhoodSample.cols();
        Eigen::MatrixXf pooled(dim, total);
        Eigen::Index at = 0;
        for (const CategoryProbe& p : probes) {
            pooled.middleCols(at, p.neighbourhoodSample.cols()) = p.neighbourhoodSample;
            at += p.neighbourhoodSample.cols();
        }
        for (Eigen::Index j = 0; j < pooled.cols(); ++j) pooled.col(j).normalize();
        gtCentroids = clusterCentroids(pooled, o.k, o.seed, o.threads);
        r.neighbourhoodLargestClusterShare = largestClusterShare(pooled, gtCentroids);
    }

    for (const NamedPredictor& p : predictors) {
        for (const char* kind : {"text", "image"}) {
            const Eigen::MatrixXf& queries = std::string(kind) == "text" ? text : image;
            Eigen::MatrixXf means(dim, n), pooled(dim, n * o.offsets);
            for (Eigen::Index c = 0; c < n; ++c) {
                const Eigen::MatrixXf mu = p.predict(queries.col(c), offsets);
                if (mu.rows() != dim || mu.cols() != o.offsets)
                    throw UsageError("query dependence: predictor '" + p.name +
                                     "' returned the wrong shape");
                means.col(c) = mu.rowwise().mean().normalized();
                pooled.middleCols(c * o.offsets, o.offsets) = mu;
            }
            QueryDependenceRow row;
            row.config = p.name;
            row.query = kind;
            row.pairwiseCosine = meanPairwiseCosine(means);
            row.retrieval = retrieval(means, around);
            row.largestClusterShare = largestClusterShare(pooled, gtCentroids);
            r.rows.push_back(row);
        }
    }
    r.probes = std::move(probes);
    return r;
}

}  // namespace proreff
