#include "core/eval/umap_scene.h"

#include <cmath>
#include <limits>
#include <numeric>

#include "core/cluster/spherical_kmeans.h"
#include "core/cluster/umap.h"
#include "core/errors.h"
#include "core/eval/cluster_eval.h"
#include "core/eval/eval_scene.h"

namespace proreff {
namespace {

struct Clustered {
    std::string name;
    Eigen::MatrixXf columns;  ///< E x n, unit
    KMeansResult km;
};

Clustered cluster(std::string name, Eigen::MatrixXf columns, const UmapSceneOptions& o) {
    for (Eigen::Index j = 0; j < columns.cols(); ++j) columns.col(j).normalize();
    KMeansOptions ko;
    ko.k = std::min<int>(o.k, int(columns.cols()));
    ko.seed = o.seed;
    ko.threads = o.threads;
    ko.sampleCap = 0;
    Clustered c{std::move(name), std::move(columns), {}};
    c.km = sphericalKMeans(c.columns, ko);
    return c;
}

/// One UMAP of every set's points; the layout split back into the sets, each centroid at the mean
/// of its cluster's laid-out points. (Laid out itself, the unit mean of a spread cluster is no
/// point's neighbour and lands where no point is drawn.)
UmapScene layOut(const std::vector<Clustered>& sets, const UmapSceneOptions& o) {
    Eigen::Index total = 0;
    for (const Clustered& c : sets) total += c.columns.cols();
    const int dim = int(sets.front().columns.rows());
    Eigen::MatrixXf all(dim, total);  // column-major: the rows umapLayout reads
    Eigen::Index at = 0;
    for (const Clustered& c : sets) {
        all.middleCols(at, c.columns.cols()) = c.columns;
        at += c.columns.cols();
    }
    UmapOptions uo;
    uo.seed = o.seed;
    uo.neighbors = int(std::min<Eigen::Index>(15, total - 1));
    const Eigen::MatrixX2f y = umapLayout(all.data(), size_t(total), dim, uo);
    UmapScene scene;
    at = 0;
    for (const Clustered& c : sets) {
        UmapSet s;
        s.name = c.name;
        s.points = y.middleRows(at, c.columns.cols());
        at += c.columns.cols();
        s.cluster = c.km.assignment;
        const Eigen::Index k = c.km.centroids.rows();
        s.centroids = Eigen::MatrixX2f::Constant(k, 2, std::numeric_limits<float>::quiet_NaN());
        std::vector<int> members(size_t(k), 0);
        Eigen::MatrixX2f total = Eigen::MatrixX2f::Zero(k, 2);
        for (size_t i = 0; i < s.cluster.size(); ++i) {
            total.row(s.cluster[i]) += s.points.row(Eigen::Index(i));
            ++members[size_t(s.cluster[i])];
        }
        for (Eigen::Index j = 0; j < k; ++j)
            if (members[size_t(j)] > 0)
                s.centroids.row(j) = total.row(j) / float(members[size_t(j)]);
        double sum = 0;
        for (float a : c.km.angles) sum += a;
        s.meanAngleToCentroid = c.km.angles.empty() ? 0.0 : sum / double(c.km.angles.size());
        scene.sets.push_back(std::move(s));
    }
    return scene;
}

}  // namespace

UmapScene umapQueryScene(const StoredFeatureCloud& cloud, FieldPredictor& predictor,
                         const UmapSceneOptions& o) {
    const std::string name = cloud.meta().encoder + " feature cloud";
    if (cloud.dim() != predictor.dim())
        throw DataError(name, "E=" + std::to_string(cloud.dim()) +
                                  " but the model has E=" + std::to_string(predictor.dim()));
    const std::vector<std::vector<size_t>> members = pointsByViewpoint(cloud);
    std::vector<size_t> order(members.size());
    std::iota(order.begin(), order.end(), size_t(0));
    auto rng = evalRng(o.seed, 21, 0);
    std::shuffle(order.begin(), order.end(), rng);
    for (size_t v : order) {
        if (members[v].size() < size_t(o.k)) continue;
        const std::vector<size_t> candidates = queryCandidates(cloud, members[v], 0.2);
        if (candidates.empty()) continue;
        const size_t query =
            candidates[std::uniform_int_distribution<size_t>(0, candidates.size() - 1)(rng)];
        const Eigen::Vector3f p = pointPosition(cloud, query);
        std::vector<size_t> within;
        for (size_t i : members[v])
            if ((pointPosition(cloud, i) - p).norm() <= o.radius) within.push_back(i);
        if (within.size() < size_t(o.k)) continue;
        const std::vector<size_t> gt = sampleWithoutReplacement(within, o.cap, rng);
        const Eigen::MatrixXf gtEmb = embeddingsOf(cloud, gt);
        Eigen::VectorXf q(cloud.dim());
        cloud.embedding(query, q.data());
        Eigen::Matrix3Xf offsets(3, long(gt.size()));
        for (size_t j = 0; j < gt.size(); ++j)
            offsets.col(long(j)) = pointPosition(cloud, gt[j]) - p;
        const TripletBatch batch = queryBatch(q, gtEmb, offsets);
        std::vector<Clustered> sets{cluster("ground truth", gtEmb, o)};
        if (predictor.available(EvalConfig::Base))
            sets.push_back(cluster("base", predictor.predict(EvalConfig::Base, batch), o));
        if (predictor.available(EvalConfig::Aligned))
            sets.push_back(cluster("aligned", predictor.predict(EvalConfig::Aligned, batch), o));
        UmapScene scene = layOut(sets, o);
        scene.viewpoint = int(v);
        scene.queryPoint = query;
        return scene;
    }
    throw DataError(name, "no viewpoint has " + std::to_string(o.k) +
                              " points within the radius of a candidate query");
}

UmapScene umapCloudScene(const StoredFeatureCloud& cloud, const UmapSceneOptions& o) {
    if (cloud.size() < size_t(std::max(o.k, 3)))
        throw DataError(cloud.meta().encoder + " feature cloud", "too few points for a map");
    std::vector<size_t> all(cloud.size());
    std::iota(all.begin(), all.end(), size_t(0));
    auto rng = evalRng(o.seed, 22, 0);
    const std::vector<size_t> sample = sampleWithoutReplacement(all, o.cap, rng);
    return layOut({cluster(cloud.meta().encoder, embeddingsOf(cloud, sample), o)}, o);
}

}  // namespace proreff
