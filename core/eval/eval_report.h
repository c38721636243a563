#pragma once
// The report of `proreff eval-field`: settings, per configuration the statistics of the
// pointwise cosine similarities (with their histogram, so figures need not recompute) and of the
// cluster distance D (with the per-query values, index-aligned across configurations), the
// paired comparisons behind the paper's claims, and what was skipped. Written as JSON (read back
// for the figures) and as a Markdown table.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/eval/eval_stats.h"
#include "core/eval/query_dependence.h"

namespace proreff {

struct EvalSettings {
    std::string data, split, encoder, model, base;  ///< model/base: paths, empty when not given
    std::vector<std::string> scans;
    int dim = 0;
    uint64_t seed = 0;
    int queries = 0, k = 0, points = 0, viewpoints = 0;
    float radius = 0.f;
    size_t gtCap = 0;
    double candidateFraction = 0.2;
    std::string protocol = "viewpoint";  ///< cluster_eval.h's EvalProtocol name
    int sceneSample = 0;                 ///< the seeded scene sample asked for (0: all)
    /// The ceiling "empirical" of D (neighbour_field.h): the folder whose train split it looks
    /// up (empty when it did not run), its pool, neighbours and tolerance (metres).
    std::string empiricalData;
    size_t empiricalPool = 0;
    int empiricalNeighbours = 0;
    float empiricalTolerance = 0.f;
};

struct ConfigResult {
    std::string config;
    SummaryStats stats;
    Histogram histogram;         ///< pointwise only
    std::vector<double> values;  ///< distance only: D per evaluated query
    /// distance only: D's centroid and spread terms per query (values = their sums)
    std::vector<double> centroidTerms, spreadTerms;
};

/// "a beats b": paired over the queries both were evaluated on (lower D is better).
struct Comparison {
    std::string a, b;
    size_t n = 0;
    double meanDifference = 0;  ///< mean of D_a - D_b (negative: a is better)
    double standardError = 0;   ///< of that mean
    double aLowerFraction = 0;  ///< fraction of queries with D_a < D_b
    bool holds() const { return n > 0 && meanDifference < 0; }
};

struct SkippedConfig {
    std::string config, why;
};

struct EvalReport {
    EvalSettings settings;
    std::vector<ConfigResult> pointwise, distance;
    std::vector<Comparison> comparisons;
    std::vector<SkippedConfig> skipped;
    size_t pointwiseViewpoints = 0, pointwiseTriplets = 0;
    size_t queriesDrawn = 0, queriesSkippedFewGt = 0;
    size_t scenes = 0, availableScenes = 0;  ///< scenes evaluated, of those the protocol offers
    /// The share of the GT offsets at which the empirical field's neighbours held a point (the
    /// rest got its fallback); 0 when it did not run.
    double empiricalCoverage = 0;
    /// Query dependence (query_dependence.h); read back without the probes' vectors.
    std::optional<QueryDependenceResult> queryDependence;
    QueryDependenceOptions queryDependenceOptions;
    double seconds = 0;

    /// The distance result of a configuration, or null.
    const ConfigResult* distanceOf(const std::string& config) const;
};

/// The paired comparison of two configurations' per-query D (sizes must agree; else UsageError).
Comparison compareDistances(const ConfigResult& a, const ConfigResult& b);
/// The comparisons of the paper's claims that the report's configurations allow: aligned vs
/// base, and aligned, base and aligned-sphere each vs random and vs mean.
std::vector<Comparison> claimComparisons(const std::vector<ConfigResult>& distance);

void writeEvalReport(const std::filesystem::path& path, const EvalReport& report);
/// Throws DataError naming the file when it is missing, not JSON, or lacks a field.
EvalReport readEvalReport(const std::filesystem::path& path);
/// The JSON text (what writeEvalReport writes) and its inverse (`source` names it in errors).
std::string evalReportJson(const EvalReport& report);
EvalReport parseEvalReport(const std::string& json, const std::string& source);

/// The Markdown tables: pointwise, distance, comparisons, skipped.
std::string evalReportMarkdown(const EvalReport& report);

}  // namespace proreff
