#include "core/eval/cluster_eval.h"

#include <algorithm>
#include <numeric>
#include <string>

#include "core/cluster/angular_wasserstein.h"
#include "core/cluster/cluster_summary.h"
#include "core/errors.h"
#include "core/eval/eval_scene.h"
#include "core/eval/neighbour_field.h"

namespace proreff {
namespace {

constexpr uint64_t kStreamQueries = 1, kStreamGt = 2, kStreamDraws = 3, kStreamScenes = 4;

KMeansOptions kmeansOptions(int k, uint64_t seed, int threads) {
    KMeansOptions o;
    o.k = k;
    o.seed = seed;
    o.threads = threads;
    return o;
}

/// Columns of an E x n matrix as the n x E row-major block summarize reads.
ClusterSummary summarizeColumns(const Eigen::MatrixXf& columns, int k, uint64_t seed, int threads) {
    return summarize(columns.data(), size_t(columns.cols()), int(columns.rows()),
                     kmeansOptions(k, seed, threads));
}

}  // namespace

const char* evalProtocolName(EvalProtocol p) {
    return p == EvalProtocol::Viewpoint ? "viewpoint" : "building";
}

std::optional<EvalProtocol> evalProtocolFromName(const std::string& name) {
    if (name == "viewpoint") return EvalProtocol::Viewpoint;
    if (name == "building") return EvalProtocol::Building;
    return std::nullopt;
}

std::vector<size_t> queryCandidates(const StoredFeatureCloud& cloud,
                                    const std::vector<size_t>& points, double fraction,
                                    Eigen::VectorXf* sceneMean) {
    const Eigen::MatrixXf emb = embeddingsOf(cloud, points);
    const Eigen::VectorXf mean = emb.rowwise().sum().normalized();
    if (sceneMean) *sceneMean = mean;
    std::vector<float> cos(points.size());
    for (size_t k = 0; k < points.size(); ++k) {
        const float n = emb.col(long(k)).norm();
        cos[k] = n > 0 ? emb.col(long(k)).dot(mean) / n : 0.f;
    }
    std::vector<size_t> out;
    for (size_t k : lowestFraction(cos, fraction)) out.push_back(points[k]);
    return out;
}

std::vector<std::pair<size_t, int>> protocolScenes(const std::vector<EvalScene>& scenes,
                                                   const ClusterEvalOptions& options,
                                                   size_t* available) {
    std::vector<std::pair<size_t, int>> all;
    for (size_t s = 0; s < scenes.size(); ++s) {
        if (options.protocol == EvalProtocol::Building) {
            all.emplace_back(s, -1);
            continue;
        }
        std::vector<char> has(scenes[s].cloud->meta().viewpoints.size(), 0);
        for (int32_t v : scenes[s].cloud->viewpoints())
            if (v >= 0 && size_t(v) < has.size()) has[size_t(v)] = 1;
        for (size_t v = 0; v < has.size(); ++v)
            if (has[v]) all.emplace_back(s, int(v));
    }
    if (available) *available = all.size();
    if (options.protocol == EvalProtocol::Building || options.scenes <= 0 ||
        size_t(options.scenes) >= all.size())
        return all;
    std::vector<size_t> idx(all.size());
    std::iota(idx.begin(), idx.end(), size_t(0));
    auto rng = evalRng(options.seed, kStreamScenes, 0);
    std::vector<std::pair<size_t, int>> out;
    for (size_t k : sampleWithoutReplacement(idx, size_t(options.scenes), rng))
        out.push_back(all[k]);
    return out;
}

std::vector<size_t> queryCandidates(const StoredFeatureCloud& cloud, double fraction, int threads,
                                    Eigen::VectorXf* sceneMean) {
    const Eigen::VectorXf mean = meanEmbedding({&cloud}, threads);
    if (sceneMean) *sceneMean = mean;
    return lowestFraction(cosinesTo(cloud, mean, threads), fraction);
}

std::vector<size_t> drawQueries(const std::vector<size_t>& candidates, int queries, uint64_t seed,
                                size_t sceneIndex) {
    auto rng = evalRng(seed, kStreamQueries, sceneIndex);
    return sampleWithoutReplacement(candidates, size_t(std::max(queries, 0)), rng);
}

WassersteinMatch clusterDistanceTerms(const Eigen::MatrixXf& predictions, const ClusterSummary& gt,
                                      int k, uint64_t seed, int threads) {
    return angularWassersteinMatch(summarizeColumns(predictions, k, seed, threads), gt);
}

double clusterDistance(const Eigen::MatrixXf& predictions, const ClusterSummary& gt, int k,
                       uint64_t seed, int threads) {
    return clusterDistanceTerms(predictions, gt, k, seed, threads).distance;
}

ClusterEvalResult clusterEval(const std::vector<EvalScene>& scenes, FieldPredictor& predictor,
                              const Eigen::VectorXf& trainMean,
                              const std::vector<EvalConfig>& configs,
                              const ClusterEvalOptions& options,
                              const std::function<void()>& progress,
                              const NeighbourField* empirical) {
    if (options.k < 1) throw UsageError("K must be >= 1, got " + std::to_string(options.k));
    for (EvalConfig c : configs) {
        if (c == EvalConfig::Empirical) {
            if (!empirical || empirical->dim() != predictor.dim())
                throw UsageError(
                    "the empirical configuration needs the train split's neighbour "
                    "field, of the clouds' E");
            continue;
        }
        if (!predictor.available(c))
            throw UsageError(std::string("configuration ") + evalConfigName(c) +
                             " needs a model that was not given");
        if (c == EvalConfig::TrainMean && trainMean.size() != predictor.dim())
            throw UsageError("the train-mean baseline needs the train scenes' mean embedding");
    }
    for (const EvalScene& e : scenes)
        if (e.cloud->dim() != predictor.dim())
            throw DataError(e.scan, "the feature cloud has E=" + std::to_string(e.cloud->dim()) +
                                        " but the model E=" + std::to_string(predictor.dim()));
    ClusterEvalResult result;
    const std::vector<std::pair<size_t, int>> units =
        protocolScenes(scenes, options, &result.availableScenes);
    result.scenes = units.size();
    // Point indices per viewpoint of the building last grouped (units come building by building).
    size_t groupedBuilding = size_t(-1);
    std::vector<std::vector<size_t>> members;
    for (size_t u = 0; u < units.size(); ++u) {
        const auto [s, viewpoint] = units[u];
        const StoredFeatureCloud& cloud = *scenes[s].cloud;
        std::vector<size_t> scenePoints;
        if (viewpoint < 0) {
            scenePoints.resize(cloud.size());
            std::iota(scenePoints.begin(), scenePoints.end(), size_t(0));
        } else {
            if (groupedBuilding != s) {
                members = pointsByViewpoint(cloud);
                groupedBuilding = s;
            }
            scenePoints = std::move(members[size_t(viewpoint)]);
        }
        // Streams are keyed by the unit's place in the full list, so a sample draws the same
        // queries for a scene as the full evaluation does.
        const uint64_t key = (uint64_t(s) << 24) | uint64_t(viewpoint + 1);
        Eigen::VectorXf sceneMean;
        const std::vector<size_t> candidates =
            viewpoint < 0
                ? queryCandidates(cloud, options.candidateFraction, options.threads, &sceneMean)
                : queryCandidates(cloud, scenePoints, options.candidateFraction, &sceneMean);
        const std::vector<size_t> queries =
            drawQueries(candidates, options.queries, options.seed, viewpoint < 0 ? s : key);
        for (size_t qi = 0; qi < queries.size(); ++qi) {
            ++result.drawn;
            const size_t point = queries[qi];
            const Eigen::Vector3f p = pointPosition(cloud, point);
            const uint64_t stream = viewpoint < 0 ? (s << 32) | qi : (key << 8) | qi;
            auto gtRng = evalRng(options.seed, kStreamGt, stream);
            std::vector<size_t> within;
            if (viewpoint < 0) {
                within = pointsWithin(cloud, p, options.radius);
            } else {
                for (size_t i : scenePoints)
                    if ((pointPosition(cloud, i) - p).squaredNorm() <=
                        options.radius * options.radius)
                        within.push_back(i);
            }
            const std::vector<size_t> gt = sampleWithoutReplacement(within, options.gtCap, gtRng);
            if (gt.size() < size_t(options.k)) {
                ++result.skippedFewGt;
                if (progress) progress();
                continue;
            }
            ClusterQuery query;
            query.scan = scenes[s].scan;
            query.viewpoint = viewpoint;
            query.point = point;
            query.gtCount = gt.size();
            const Eigen::MatrixXf gtEmb = embeddingsOf(cloud, gt);
            Eigen::VectorXf q(cloud.dim());
            cloud.embedding(point, q.data());
            Eigen::Matrix3Xf offsets(3, long(gt.size()));
            for (size_t j = 0; j < gt.size(); ++j)
                offsets.col(long(j)) = pointPosition(cloud, gt[j]) - p;
            const uint64_t kmSeed = options.seed ^ (stream << 8);
            const ClusterSummary gtSummary =
                summarizeColumns(gtEmb, options.k, kmSeed, options.threads);
            for (EvalConfig c : configs) {
                auto draws = evalRng(options.seed, kStreamDraws + uint64_t(c), stream);
                Eigen::MatrixXf pred;
                if (isPointwiseConfig(c)) {
                    pred = predictor.predict(c, queryBatch(q, gtEmb, offsets));
                } else if (c == EvalConfig::AlignedSphere || c == EvalConfig::BaseSphere) {
                    const Eigen::Matrix3Xf sphere = sphereOffsets(gt.size(), options.radius, draws);
                    const Eigen::MatrixXf self = q.replicate(1, long(gt.size()));
                    pred =
                        predictor.predict(c == EvalConfig::BaseSphere ? EvalConfig::Base
                                                                      : EvalConfig::AlignedOriginal,
                                          queryBatch(q, self, sphere));
                } else if (c == EvalConfig::AlignedShuffled) {
                    std::vector<long> perm(gt.size());
                    std::iota(perm.begin(), perm.end(), 0L);
                    std::shuffle(perm.begin(), perm.end(), draws);
                    Eigen::MatrixXf shuffled(gtEmb.rows(), gtEmb.cols());
                    for (long j = 0; j < gtEmb.cols(); ++j)
                        shuffled.col(j) = gtEmb.col(perm[size_t(j)]);
                    pred = predictor.predict(EvalConfig::Aligned, queryBatch(q, shuffled, offsets));
                } else if (c == EvalConfig::Random) {
                    std::normal_distribution<float> gauss(0.f, 1.f);
                    pred.resize(cloud.dim(), long(gt.size()));
                    for (long j = 0; j < pred.cols(); ++j) {
                        for (long e = 0; e < pred.rows(); ++e) pred(e, j) = gauss(draws);
                        pred.col(j).normalize();
                    }
                } else if (c == EvalConfig::SceneSample) {
                    std::uniform_int_distribution<size_t> pick(0, scenePoints.size() - 1);
                    std::vector<size_t> drawn(gt.size());
                    for (size_t& d : drawn) d = scenePoints[pick(draws)];
                    pred = embeddingsOf(cloud, drawn);
                } else if (c == EvalConfig::Empirical) {
                    NeighbourPrediction np = empirical->predict(q, offsets);
                    query.empiricalCovered = np.covered;
                    pred = std::move(np.mu);
                } else if (c == EvalConfig::Mean) {
                    pred = sceneMean.replicate(1, long(gt.size()));
                } else {
                    pred = trainMean.replicate(1, long(gt.size()));
                }
                const WassersteinMatch m =
                    clusterDistanceTerms(pred, gtSummary, options.k, kmSeed, options.threads);
                query.distance[c] = m.distance;
                query.centroidTerm[c] = m.centroidTerm;
                query.spreadTerm[c] = m.spreadTerm;
            }
            result.queries.push_back(std::move(query));
            if (progress) progress();
        }
    }
    return result;
}

}  // namespace proreff
