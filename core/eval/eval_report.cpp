#include "core/eval/eval_report.h"

#include <fmt/core.h>
#include <fmt/ranges.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "core/errors.h"
#include "core/io/atomic_file.h"
#include "core/io/file_bytes.h"

namespace proreff {
namespace {

using Json = nlohmann::ordered_json;
constexpr const char* kFormat = "proreff-eval-field";
constexpr int kVersion = 1;

Json statsJson(const SummaryStats& s) {
    return Json{{"n", s.n},           {"mean", s.mean}, {"std", s.std},
                {"median", s.median}, {"min", s.min},   {"max", s.max}};
}

SummaryStats statsFrom(const Json& j) {
    SummaryStats s;
    s.n = j.at("n").get<size_t>();
    s.mean = j.at("mean").get<double>();
    s.std = j.at("std").get<double>();
    s.median = j.at("median").get<double>();
    s.min = j.at("min").get<double>();
    s.max = j.at("max").get<double>();
    return s;
}

const char* verdict(const Comparison& c) {
    return c.n == 0 ? "n/a" : c.holds() ? "yes" : "no";
}

}  // namespace

const ConfigResult* EvalReport::distanceOf(const std::string& config) const {
    for (const ConfigResult& r : distance)
        if (r.config == config) return &r;
    return nullptr;
}

Comparison compareDistances(const ConfigResult& a, const ConfigResult& b) {
    if (a.values.size() != b.values.size())
        throw UsageError("compare " + a.config + " and " + b.config + ": " +
                         std::to_string(a.values.size()) + " and " +
                         std::to_string(b.values.size()) + " queries");
    Comparison c;
    c.a = a.config;
    c.b = b.config;
    c.n = a.values.size();
    if (c.n == 0) return c;
    std::vector<double> diff(c.n);
    size_t lower = 0;
    for (size_t i = 0; i < c.n; ++i) {
        diff[i] = a.values[i] - b.values[i];
        lower += a.values[i] < b.values[i];
    }
    const SummaryStats s = summaryStats(diff);
    c.meanDifference = s.mean;
    c.standardError = s.std / std::sqrt(double(c.n));
    c.aLowerFraction = double(lower) / double(c.n);
    return c;
}

std::vector<Comparison> claimComparisons(const std::vector<ConfigResult>& distance) {
    const auto find = [&](const std::string& name) -> const ConfigResult* {
        for (const ConfigResult& r : distance)
            if (r.config == name) return &r;
        return nullptr;
    };
    const std::vector<std::pair<std::string, std::string>> claims{
        {"aligned", "base"},
        {"aligned", "random"},
        {"aligned", "mean"},
        {"base", "random"},
        {"base", "mean"},
        {"aligned-sphere", "random"},
        {"aligned-sphere", "mean"},
        {"aligned", "aligned-original"},
        {"aligned-sphere", "base-sphere"},
        {"aligned", "aligned-shuffled"},
        {"aligned-sphere", "scene-sample"},
        {"base", "scene-sample"},
        {"aligned", "empirical"},
        {"aligned-sphere", "empirical"},
        {"base", "empirical"},
        {"empirical", "mean"}};
    std::vector<Comparison> out;
    for (const auto& [a, b] : claims) {
        const ConfigResult *ra = find(a), *rb = find(b);
        if (ra && rb) out.push_back(compareDistances(*ra, *rb));
    }
    return out;
}

namespace {

Json queryDependenceJson(const QueryDependenceResult& q, const QueryDependenceOptions& o) {
    Json probes = Json::array();
    for (const CategoryProbe& p : q.probes)
        probes.push_back(Json{{"category", p.category},
                              {"objects", p.objects},
                              {"object_points", p.objectPoints},
                              {"neighbourhood_points", p.neighbourhoodPoints}});
    Json rows = Json::array();
    for (const QueryDependenceRow& r : q.rows)
        rows.push_back(Json{{"config", r.config},
                            {"query", r.query},
                            {"pairwise_cosine", r.pairwiseCosine},
                            {"top1", r.retrieval.top1},
                            {"top5", r.retrieval.top5},
                            {"mean_rank", r.retrieval.meanRank},
                            {"largest_cluster_share", r.largestClusterShare}});
    return Json{{"radius", o.radius},
                {"offsets", o.offsets},
                {"k", o.k},
                {"categories", probes},
                {"left_out", q.leftOut},
                {"chance_top1", q.chance()},
                {"text_pairwise_cosine", q.textPairwiseCosine},
                {"image_pairwise_cosine", q.imagePairwiseCosine},
                {"neighbourhood_pairwise_cosine", q.neighbourhoodPairwiseCosine},
                {"neighbourhood_largest_cluster_share", q.neighbourhoodLargestClusterShare},
                {"rows", rows}};
}

QueryDependenceResult queryDependenceFrom(const Json& j, QueryDependenceOptions& o) {
    QueryDependenceResult q;
    o.radius = j.at("radius").get<float>();
    o.offsets = j.at("offsets").get<int>();
    o.k = j.at("k").get<int>();
    for (const Json& p : j.at("categories")) {
        CategoryProbe c;
        c.category = p.at("category").get<std::string>();
        c.objects = p.at("objects").get<size_t>();
        c.objectPoints = p.at("object_points").get<size_t>();
        c.neighbourhoodPoints = p.at("neighbourhood_points").get<size_t>();
        q.probes.push_back(std::move(c));
    }
    q.leftOut = j.at("left_out").get<std::vector<std::string>>();
    q.textPairwiseCosine = j.at("text_pairwise_cosine").get<double>();
    q.imagePairwiseCosine = j.at("image_pairwise_cosine").get<double>();
    q.neighbourhoodPairwiseCosine = j.at("neighbourhood_pairwise_cosine").get<double>();
    q.neighbourhoodLargestClusterShare = j.at("neighbourhood_largest_cluster_share").get<double>();
    for (const Json& r : j.at("rows")) {
        QueryDependenceRow row;
        row.config = r.at("config").get<std::string>();
        row.query = r.at("query").get<std::string>();
        row.pairwiseCosine = r.at("pairwise_cosine").get<double>();
        row.retrieval.top1 = r.at("top1").get<double>();
        row.retrieval.top5 = r.at("top5").get<double>();
        row.retrieval.meanRank = r.at("mean_rank").get<double>();
        row.largestClusterShare = r.at("largest_cluster_share").get<double>();
        q.rows.push_back(row);
    }
    return q;
}

std::string queryDependenceMarkdown(const QueryDependenceResult& q,
                                    const QueryDependenceOptions& o) {
    std::string md = fmt::format(
        "**Query dependence**: per target category, m(q) = the mean prediction on the {} m sphere "
        "({} offsets) for its text or image query, matched against the {} categories' "
        "ground-truth neighbourhoods (points within {} m of the category's objects, outside "
        "them); chance top-1 {:.1f}%. `query` is the raw query itself (a field that echoes "
        "it).\n\n",
        o.radius, o.offsets, q.probes.size(), o.radius, 100 * q.chance());
    md +=
        "| configuration | query | mean pairwise cos of m(q) | retrieval top-1 | top-5 | mean "
        "rank | in the largest of the K = " +
        std::to_string(o.k) + " GT clusters |\n|---|---|---:|---:|---:|---:|---:|\n";
    for (const QueryDependenceRow& r : q.rows)
        md += fmt::format("| {} | {} | {:.3f} | {:.1f}% | {:.1f}% | {:.1f} | {:.0f}% |\n", r.config,
                          r.query, r.pairwiseCosine, 100 * r.retrieval.top1, 100 * r.retrieval.top5,
                          r.retrieval.meanRank, 100 * r.largestClusterShare);
    md += fmt::format(
        "\nReferences: mean pairwise cos of the text queries {:.3f}, of the image queries {:.3f}, "
        "of the GT neighbourhoods {:.3f}; the pooled GT neighbourhood points in their largest "
        "cluster: {:.0f}%.{}\n\n",
        q.textPairwiseCosine, q.imagePairwiseCosine, q.neighbourhoodPairwiseCosine,
        100 * q.neighbourhoodLargestClusterShare,
        q.leftOut.empty() ? std::string()
                          : fmt::format(" Left out (no object or neighbourhood points): {}.",
                                        fmt::join(q.leftOut, ", ")));
    return md;
}

}  // namespace

std::string evalReportJson(const EvalReport& r) {
    const EvalSettings& s = r.settings;
    Json j;
    j["format"] = kFormat;
    j["version"] = kVersion;
    j["settings"] = Json{{"data", s.data},
                         {"split", s.split},
                         {"encoder", s.encoder},
                         {"model", s.model},
                         {"base", s.base},
                         {"scans", s.scans},
                         {"embedding_dim", s.dim},
                         {"seed", s.seed},
                         {"queries", s.queries},
                         {"k", s.k},
                         {"radius", s.radius},
                         {"gt_cap", s.gtCap},
                         {"candidate_fraction", s.candidateFraction},
                         {"protocol", s.protocol},
                         {"scene_sample", s.sceneSample},
                         {"points", s.points},
                         {"viewpoints", s.viewpoints}};
    if (!s.empiricalData.empty())
        j["settings"]["empirical"] = Json{{"data", s.empiricalData},
                                          {"pool", s.empiricalPool},
                                          {"neighbours", s.empiricalNeighbours},
                                          {"tolerance", s.empiricalTolerance}};
    Json pointwise = Json::object();
    for (const ConfigResult& c : r.pointwise) {
        Json e = statsJson(c.stats);
        e["histogram"] =
            Json{{"lo", c.histogram.lo}, {"hi", c.histogram.hi}, {"counts", c.histogram.counts}};
        pointwise[c.config] = e;
    }
    j["pointwise"] = Json{{"viewpoints", r.pointwiseViewpoints},
                          {"triplets", r.pointwiseTriplets},
                          {"configs", pointwise}};
    Json distance = Json::object();
    for (const ConfigResult& c : r.distance) {
        Json e = statsJson(c.stats);
        e["values"] = c.values;
        e["centroid_terms"] = c.centroidTerms;
        e["spread_terms"] = c.spreadTerms;
        distance[c.config] = e;
    }
    j["distance"] = Json{{"scenes", r.scenes},
                         {"available_scenes", r.availableScenes},
                         {"queries_drawn", r.queriesDrawn},
                         {"queries_skipped_few_gt", r.queriesSkippedFewGt},
                         {"empirical_coverage", r.empiricalCoverage},
                         {"configs", distance}};
    Json comparisons = Json::array();
    for (const Comparison& c : r.comparisons)
        comparisons.push_back(Json{{"a", c.a},
                                   {"b", c.b},
                                   {"n", c.n},
                                   {"mean_difference", c.meanDifference},
                                   {"standard_error", c.standardError},
                                   {"a_lower_fraction", c.aLowerFraction},
                                   {"a_beats_b", c.holds()}});
    j["comparisons"] = comparisons;
    Json skipped = Json::array();
    for (const SkippedConfig& k : r.skipped)
        skipped.push_back(Json{{"config", k.config}, {"why", k.why}});
    j["skipped"] = skipped;
    if (r.queryDependence)
        j["query_dependence"] = queryDependenceJson(*r.queryDependence, r.queryDependenceOptions);
    j["seconds"] = r.seconds;
    return j.dump(1) + "\n";
}

EvalReport parseEvalReport(const std::string& text, const std::string& source) {
    EvalReport r;
    try {
        const Json j = Json::parse(text);
        if (j.value("format", std::string()) != kFormat)
            throw DataError(source, std::string("not an eval-field report (\"format\" is not \"") +
                                        kFormat + "\")");
        if (j.at("version").get<int>() != kVersion)
            throw DataError(source, "unsupported report version " + j.at("version").dump());
        const Json& s = j.at("settings");
        EvalSettings& e = r.settings;
        e.data = s.at("data").get<std::string>();
        e.split = s.at("split").get<std::string>();
        e.encoder = s.at("encoder").get<std::string>();
        e.model = s.at("model").get<std::string>();
        e.base = s.at("base").get<std::string>();
        e.scans = s.at("scans").get<std::vector<std::string>>();
        e.dim = s.at("embedding_dim").get<int>();
        e.seed = s.at("seed").get<uint64_t>();
        e.queries = s.at("queries").get<int>();
        e.k = s.at("k").get<int>();
        e.radius = s.at("radius").get<float>();
        e.gtCap = s.at("gt_cap").get<size_t>();
        e.candidateFraction = s.at("candidate_fraction").get<double>();
        e.protocol = s.value("protocol", std::string("building"));
        e.sceneSample = s.value("scene_sample", 0);
        e.points = s.at("points").get<int>();
        e.viewpoints = s.at("viewpoints").get<int>();
        if (s.contains("empirical")) {
            const Json& m = s.at("empirical");
            e.empiricalData = m.at("data").get<std::string>();
            e.empiricalPool = m.at("pool").get<size_t>();
            e.empiricalNeighbours = m.at("neighbours").get<int>();
            e.empiricalTolerance = m.at("tolerance").get<float>();
        }
        const Json& p = j.at("pointwise");
        r.pointwiseViewpoints = p.at("viewpoints").get<size_t>();
        r.pointwiseTriplets = p.at("triplets").get<size_t>();
        for (const auto& [name, c] : p.at("configs").items()) {
            ConfigResult cr;
            cr.config = name;
            cr.stats = statsFrom(c);
            const Json& h = c.at("histogram");
            cr.histogram.lo = h.at("lo").get<double>();
            cr.histogram.hi = h.at("hi").get<double>();
            cr.histogram.counts = h.at("counts").get<std::vector<uint64_t>>();
            if (cr.histogram.counts.empty() || !(cr.histogram.hi > cr.histogram.lo))
                throw DataError(source, "pointwise." + name + ": empty or inverted histogram");
            r.pointwise.push_back(std::move(cr));
        }
        const Json& d = j.at("distance");
        r.queriesDrawn = d.at("queries_drawn").get<size_t>();
        r.queriesSkippedFewGt = d.at("queries_skipped_few_gt").get<size_t>();
        r.scenes = d.value("scenes", size_t(0));
        r.availableScenes = d.value("available_scenes", size_t(0));
        r.empiricalCoverage = d.value("empirical_coverage", 0.0);
        for (const auto& [name, c] : d.at("configs").items()) {
            ConfigResult cr;
            cr.config = name;
            cr.stats = statsFrom(c);
            cr.values = c.at("values").get<std::vector<double>>();
            cr.centroidTerms = c.value("centroid_terms", std::vector<double>{});
            cr.spreadTerms = c.value("spread_terms", std::vector<double>{});
            r.distance.push_back(std::move(cr));
        }
        for (const Json& c : j.at("comparisons")) {
            Comparison k;
            k.a = c.at("a").get<std::string>();
            k.b = c.at("b").get<std::string>();
            k.n = c.at("n").get<size_t>();
            k.meanDifference = c.at("mean_difference").get<double>();
            k.standardError = c.at("standard_error").get<double>();
            k.aLowerFraction = c.at("a_lower_fraction").get<double>();
            r.comparisons.push_back(k);
        }
        for (const Json& k : j.at("skipped"))
            r.skipped.push_back(
                {k.at("config").get<std::string>(), k.at("why").get<std::string>()});
        if (j.contains("query_dependence"))
            r.queryDependence =
                queryDependenceFrom(j.at("query_dependence"), r.queryDependenceOptions);
        r.seconds = j.at("seconds").get<double>();
    } catch (const nlohmann::json::exception& e) {
        throw DataError(source, std::string("malformed eval-field report: ") + e.what());
    }
    return r;
}

void writeEvalReport(const std::filesystem::path& path, const EvalReport& report) {
    const std::string text = evalReportJson(report);
    AtomicFileWriter w(path, false);
    w.write(text.data(), text.size());
    w.commit();
}

EvalReport readEvalReport(const std::filesystem::path& path) {
    if (!std::filesystem::exists(path)) throw DataError(path.string(), "no such report");
    return parseEvalReport(readFileBytes(path), path.string());
}

std::string evalReportMarkdown(const EvalReport& r) {
    const EvalSettings& s = r.settings;
    std::string md;
    std::string scans;
    for (const auto& scan : s.scans) scans += (scans.empty() ? "" : ", ") + scan;
    md += fmt::format("Predictive evaluation on the {} split ({}), {} E={}, seed {}.\n\n", s.split,
                      scans, s.encoder, s.dim, s.seed);
    if (!r.pointwise.empty()) {
        md += fmt::format(
            "**Pointwise cosine similarity** cos(mu, q_j) over the N^2 triplets of {} viewpoints "
            "(N = {}, no augmentation; higher is better)\n\n",
            r.pointwiseViewpoints, s.points);
        md += "| configuration | mean | std | median | n |\n|---|---:|---:|---:|---:|\n";
        for (const ConfigResult& c : r.pointwise)
            md += fmt::format("| {} | {:.4f} | {:.4f} | {:.4f} | {} |\n", c.config, c.stats.mean,
                              c.stats.std, c.stats.median, c.stats.n);
        md += "\n";
    }
    if (!r.distance.empty()) {
        md += fmt::format(
            "**Cluster-based angular Wasserstein distance** D (radians; lower is better), {} "
            "protocol: {} scenes{}; K = {}, GT = the scene's points within {} m (at most {}), {} "
            "of {} drawn queries used ({} had fewer than K GT points). D = centroid term (mean "
            "matched centroid angle) + spread term (mean |sigma difference|).\n\n",
            s.protocol, r.scenes,
            r.availableScenes > r.scenes
                ? fmt::format(" (a seeded sample of the {} the val split offers)",
                              r.availableScenes)
                : std::string(),
            s.k, s.radius, s.gtCap, r.queriesDrawn - r.queriesSkippedFewGt, r.queriesDrawn,
            r.queriesSkippedFewGt);
        md +=
            "| configuration | mean | std | median | n | centroid term | spread term |\n"
            "|---|---:|---:|---:|---:|---:|---:|\n";
        const auto average = [](const std::vector<double>& v) {
            double sum = 0;
            for (double x : v) sum += x;
            return v.empty() ? std::nan("") : sum / double(v.size());
        };
        for (const ConfigResult& c : r.distance)
            md += fmt::format("| {} | {:.4f} | {:.4f} | {:.4f} | {} | {:.4f} | {:.4f} |\n",
                              c.config, c.stats.mean, c.stats.std, c.stats.median, c.stats.n,
                              average(c.centroidTerms), average(c.spreadTerms));
        md += "\n";
        if (!s.empiricalData.empty() && r.distanceOf("empirical"))
            md += fmt::format(
                "`empirical` is the ceiling: the train split of {} looked up, not learned (the {} "
                "points most like the query among {} drawn train points; at each, the embedding "
                "its own observation holds within {} m of the offset; {:.0f}% of the GT offsets "
                "found one, the rest the neighbours' mean).\n\n",
                s.empiricalData, s.empiricalNeighbours, s.empiricalPool, s.empiricalTolerance,
                100 * r.empiricalCoverage);
    }
    if (!r.comparisons.empty()) {
        md += "**Paired comparisons** over the same queries (D_a - D_b < 0: a beats b)\n\n";
        md +=
            "| a | b | mean D_a - D_b | std. error | queries with D_a < D_b | a beats b |\n"
            "|---|---|---:|---:|---:|---|\n";
        for (const Comparison& c : r.comparisons)
            md +=
                fmt::format("| {} | {} | {:+.4f} | {:.4f} | {:.0f}% | {} |\n", c.a, c.b,
                            c.meanDifference, c.standardError, 100 * c.aLowerFraction, verdict(c));
        md += "\n";
    }
    if (r.queryDependence)
        md += queryDependenceMarkdown(*r.queryDependence, r.queryDependenceOptions);
    for (const SkippedConfig& k : r.skipped)
        md += fmt::format("- skipped `{}`: {}\n", k.config, k.why);
    if (!r.skipped.empty()) md += "\n";
    return md;
}

}  // namespace proreff
