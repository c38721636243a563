#include "core/eval/field_evaluation.h"

#include <fmt/core.h>

#include <chrono>
#include <optional>

#include "core/errors.h"
#include "core/eval/eval_scene.h"
#include "core/field/field_io.h"
#include "core/matterport/house_file.h"
#include "core/matterport/images.h"
#include "core/util/progress.h"
#include "core/world/data_folder.h"

namespace proreff {
namespace fs = std::filesystem;

std::vector<EvalScene> openEvalScenes(const fs::path& data, const std::vector<std::string>& scans,
                                      const std::string& encoder) {
    std::vector<EvalScene> scenes;
    for (const std::string& scan : scans) {
        const fs::path dir = featureDir(data, scan, encoder);
        if (!fs::exists(dir / "meta.json"))
            throw DataError(dir.string(), "no " + encoder +
                                              " feature cloud (run `proreff extract --data " +
                                              data.string() + " --encoder " + encoder + "` first)");
        scenes.push_back({scan, std::make_shared<const StoredFeatureCloud>(dir)});
    }
    return scenes;
}

namespace {

LoadedField loadModel(const fs::path& path, int dim, const std::string& clouds) {
    if (!fs::exists(path)) throw DataError(path.string(), "no such model file");
    return loadField(path, dim, clouds);
}

std::vector<std::string> splitOf(const DataFolder& folder, const std::string& split) {
    const auto it = folder.splits.find(split);
    if (it == folder.splits.end() || it->second.empty())
        throw DataError(splitListPath(folder.root, split).string(),
                        "the " + split + " split lists no scans");
    return it->second;
}

ConfigResult resultOf(EvalConfig c, std::vector<double> values) {
    ConfigResult r;
    r.config = evalConfigName(c);
    r.stats = summaryStats(values);
    r.values = std::move(values);
    return r;
}

}  // namespace

EvalReport evaluateField(const FieldEvaluationOptions& o) {
    const auto t0 = std::chrono::steady_clock::now();
    const DataFolder folder = openDataFolder(o.data);
    const std::vector<std::string> scans = splitOf(folder, o.split);
    const std::vector<EvalScene> scenes = openEvalScenes(o.data, scans, o.encoder);
    const int dim = scenes.front().cloud->dim();
    for (const EvalScene& s : scenes)
        if (s.cloud->dim() != dim)
            throw DataError(
                featureDir(o.data, s.scan, o.encoder).string(),
                fmt::format("E={} but {} has E={}", s.cloud->dim(), scenes.front().scan, dim));
    const std::string cloudsName =
        fmt::format("the {} feature clouds ({})", o.encoder,
                    featureDir(o.data, scans.front(), o.encoder).string());

    std::optional<LoadedField> aligned, base;
    fs::path alignedPath, basePath = o.base;
    LoadedField first = loadModel(o.model, dim, cloudsName);
    if (first.align) {
        aligned.emplace(std::move(first));
        alignedPath = o.model;
    } else {
        if (!o.base.empty())
            throw DataError(o.model.string(),
                            "has no alignment network, and --base gives the base model already");
        base.emplace(std::move(first));
        basePath = o.model;
    }
    if (!o.base.empty()) {
        base.emplace(loadModel(o.base, dim, cloudsName));
        if (base->align)
            fmt::print(stderr, "note: {} holds an alignment network; only its field is used\n",
                       o.base.string());
    }

    EvalReport report;
    EvalSettings& s = report.settings;
    s.data = o.data.string();
    s.split = o.split;
    s.encoder = o.encoder;
    s.model = alignedPath.string();
    s.base = basePath.string();
    s.scans = scans;
    s.dim = dim;
    s.seed = o.cluster.seed;
    s.queries = o.cluster.queries;
    s.k = o.cluster.k;
    s.radius = o.cluster.radius;
    s.gtCap = o.cluster.gtCap;
    s.candidateFraction = o.cluster.candidateFraction;
    s.protocol = evalProtocolName(o.cluster.protocol);
    s.sceneSample = o.cluster.scenes;
    s.points = o.pointwise.points;
    s.viewpoints = o.pointwise.viewpoints;

    FieldPredictor predictor(base ? &base->field : nullptr, aligned ? &aligned->field : nullptr,
                             aligned ? &*aligned->align : nullptr, o.threads);
    std::vector<EvalConfig> pointwiseConfigs, distanceConfigs;
    Eigen::VectorXf trainMean;
    std::unique_ptr<NeighbourField> neighbourField;
    for (EvalConfig c : allEvalConfigs()) {
        if (c == EvalConfig::Empirical) {
            if (o.empirical.empty() && o.empiricalData.empty()) continue;
            const fs::path from = o.empiricalData.empty() ? o.data : o.empiricalData;
            const DataFolder trainFolder = from == o.data ? folder : openDataFolder(from);
            const auto it = trainFolder.splits.find("train");
            if (it == trainFolder.splits.end() || it->second.empty()) {
                report.skipped.push_back(
                    {"empirical", from.string() +
                                      " lists no train scans (the ceiling of D looks them up: "
                                      "give --empirical-data TRAIN)"});
                continue;
            }
            std::vector<std::shared_ptr<const StoredFeatureCloud>> train;
            for (const EvalScene& t : openEvalScenes(from, it->second, o.encoder))
                train.push_back(t.cloud);
            if (train.front()->dim() != dim)
                throw DataError(featureDir(from, it->second.front(), o.encoder).string(),
                                fmt::format("train clouds have E={} but the {} split E={}",
                                            train.front()->dim(), o.split, dim));
            NeighbourFieldOptions no = o.neighbourField;
            no.threads = o.threads;
            no.seed = o.cluster.seed;
            neighbourField = std::make_unique<NeighbourField>(std::move(train), no);
            s.empiricalData = from.string();
            s.empiricalPool = neighbourField->poolSize();
            s.empiricalNeighbours = no.neighbours;
            s.empiricalTolerance = no.tolerance;
            distanceConfigs.push_back(c);
            continue;
        }
        if (!predictor.available(c)) {
            report.skipped.push_back(
                {evalConfigName(c), needsBaseModel(c)
                                        ? "no base model (give one with --base)"
                                        : "no aligned model (--model has no alignment network)"});
            continue;
        }
        if (c == EvalConfig::TrainMean) {
            const auto it = folder.splits.find("train");
            if (it == folder.splits.end() || it->second.empty()) {
                report.skipped.push_back({"train-mean", "the data folder lists no train scans"});
                continue;
            }
            const std::vector<EvalScene> train = openEvalScenes(o.data, it->second, o.encoder);
            std::vector<const StoredFeatureCloud*> clouds;
            for (const EvalScene& t : train) clouds.push_back(t.cloud.get());
            trainMean = meanEmbedding(clouds, o.threads);
            if (trainMean.size() != dim)
                throw DataError(featureDir(o.data, it->second.front(), o.encoder).string(),
                                fmt::format("train clouds have E={} but the {} split E={}",
                                            trainMean.size(), o.split, dim));
        }
        if (isPointwiseConfig(c) || c == EvalConfig::TrainMean) pointwiseConfigs.push_back(c);
        distanceConfigs.push_back(c);
    }

    std::vector<std::shared_ptr<const StoredFeatureCloud>> clouds;
    for (const EvalScene& e : scenes) clouds.push_back(e.cloud);
    {
        std::optional<ProgressBar> bar;
        if (o.progress)
            bar.emplace("pointwise", pointwiseViewpointCount(clouds, o.pointwise), "viewpoints");
        const PointwiseResult pw =
            pointwiseEval(clouds, predictor, pointwiseConfigs, o.pointwise, trainMean, [&] {
                if (bar) bar->advance();
            });
        report.pointwiseViewpoints = pw.viewpoints;
        report.pointwiseTriplets = pw.triplets;
        for (EvalConfig c : pointwiseConfigs) {
            const std::vector<float>& cos = pw.cosines.at(c);
            ConfigResult r;
            r.config = evalConfigName(c);
            r.histogram = Histogram(-1.0, 1.0, o.bins);
            std::vector<double> values(cos.begin(), cos.end());
            for (double v : values) r.histogram.add(v);
            r.stats = summaryStats(std::move(values));
            report.pointwise.push_back(std::move(r));
        }
    }
    {
        std::optional<ProgressBar> bar;
        if (o.progress)
            bar.emplace(
                "distance",
                protocolScenes(scenes, o.cluster).size() * size_t(std::max(0, o.cluster.queries)),
                "queries");
        const ClusterEvalResult ce = clusterEval(
            scenes, predictor, trainMean, distanceConfigs, o.cluster,
            [&] {
                if (bar) bar->advance();
            },
            neighbourField.get());
        if (ce.drawn > 0 && ce.queries.empty())
            throw UsageError(fmt::format(
                "none of the {} drawn queries has K = {} ground-truth points within {:g} m "
                "(--k is too large for these scenes)",
                ce.drawn, o.cluster.k, o.cluster.radius));
        report.queriesDrawn = ce.drawn;
        report.queriesSkippedFewGt = ce.skippedFewGt;
        report.scenes = ce.scenes;
        report.availableScenes = ce.availableScenes;
        if (neighbourField) {
            size_t covered = 0, offsets = 0;
            for (const ClusterQuery& q : ce.queries) {
                covered += q.empiricalCovered;
                offsets += q.gtCount;
            }
            report.empiricalCoverage = offsets ? double(covered) / double(offsets) : 0.0;
        }
        for (EvalConfig c : distanceConfigs) {
            std::vector<double> values, centroid, spread;
            for (const ClusterQuery& q : ce.queries) {
                values.push_back(q.distance.at(c));
                centroid.push_back(q.centroidTerm.at(c));
                spread.push_back(q.spreadTerm.at(c));
            }
            ConfigResult& r = report.distance.emplace_back(resultOf(c, std::move(values)));
            r.centroidTerms = std::move(centroid);
            r.spreadTerms = std::move(spread);
        }
    }
    report.comparisons = claimComparisons(report.distance);
    report.queryDependenceOptions = o.queryDependence;
    if (o.categories.empty()) {
        report.skipped.push_back({"query-dependence", "no target categories given"});
    } else {
        std::vector<House> houses;
        for (const EvalScene& e : scenes) {
            const fs::path house = houseFilePath(o.data, e.scan);
            if (!fs::exists(house))
                throw DataError(house.string(),
                                "no .house file (the object "
                                "boxes of the query-dependence "
                                "probes)");
            houses.push_back(readHouseFile(house));
        }
        QueryDependenceOptions qo = o.queryDependence;
        qo.threads = o.threads;
        std::vector<std::string> leftOut;
        std::vector<CategoryProbe> probes =
            categoryProbes(scenes, houses, o.categories, o.texts, qo, &leftOut);
        if (probes.size() < 2) {
            report.skipped.push_back(
                {"query-dependence",
                 fmt::format("only {} of {} categories have object and neighbourhood points",
                             probes.size(), o.categories.size())});
        } else {
            std::vector<NamedPredictor> predictors;
            if (base) predictors.push_back({"base-sphere", fieldSpherePredictor(base->field)});
            if (aligned)
                predictors.push_back({"aligned-sphere", fieldSpherePredictor(aligned->field)});
            predictors.push_back({"query", echoPredictor()});
            std::optional<CeilingTable> ceiling;
            if (!o.empirical.empty()) {
                ceiling = readCeilingTable(o.empirical);
                if (ceiling->dim != int(probes.front().text.size()))
                    throw DataError(o.empirical.string(),
                                    "its embedding width " + std::to_string(ceiling->dim) +
                                        " is not the clouds' " +
                                        std::to_string(probes.front().text.size()));
                predictors.push_back(
                    {"empirical", empiricalPredictor(*ceiling, probes, qo.radius)});
            }
            report.queryDependence = queryDependence(std::move(probes), predictors, qo);
            report.queryDependence->leftOut = leftOut;
        }
    }
    report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return report;
}

}  // namespace proreff
