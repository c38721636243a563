// proreff eval-field: the predictive evaluation of trained fields on the val buildings
// (core/eval/field_evaluation.h): pointwise cosine similarities and the cluster-based angular
// Wasserstein distance per configuration, written as JSON and Markdown.
#include <fmt/core.h>

#include <cmath>
#include <filesystem>

#include "app/commands.h"
#include "app/field_fit.h"
#include "app/option_checks.h"
#include "core/data/text_side.h"
#include "core/errors.h"
#include "core/eval/field_evaluation.h"
#include "core/io/atomic_file.h"
#include "core/io/output_policy.h"
#include "core/world/data_folder.h"

namespace proreff::app {
namespace {

namespace fs = std::filesystem;

struct Options {
    FieldEvaluationOptions eval;
    fs::path out, markdown;
    size_t gtCap = 4000;
    float queryRadius = 1.f;
    std::string protocol = "viewpoint";
    int queries = -1;
    int empiricalPool = 400000;
    bool allowForeignField = false;
};

void run(Options o) {
    const fs::path md = o.markdown.empty() ? fs::path(o.out).replace_extension(".md") : o.markdown;
    declareInputTree(o.eval.data, "the data folder");
    declareInputFile(o.eval.model, "the model");
    declareInputFile(o.eval.base, "the base model");
    declareInputFile(o.eval.empirical, "the empirical ceiling's table");
    declareInputTree(o.eval.empiricalData, "the empirical ceiling's train data folder");
    claimOutput(o.out, "--out");
    claimOutput(md, "--markdown");
    for (const fs::path& field : {o.eval.model, o.eval.base})
        if (!field.empty())
            checkFieldFits(loadField(field).info, field, o.eval.data, o.allowForeignField);
    if (o.eval.cluster.k < 1) throw UsageError("--k must be >= 1");
    if (!(o.eval.cluster.radius > 0)) throw UsageError("--radius must be positive");
    o.eval.cluster.gtCap = o.gtCap;
    o.eval.neighbourField.pool = size_t(o.empiricalPool);
    o.eval.cluster.threads = o.eval.threads;
    o.eval.pointwise.seed = o.eval.cluster.seed;
    if (o.queryRadius <= 0 || !std::isfinite(o.queryRadius))
        throw UsageError("--query-radius must be a positive number of metres");
    o.eval.cluster.protocol = *evalProtocolFromName(o.protocol);
    o.eval.cluster.queries =
        o.queries >= 0 ? o.queries : (o.eval.cluster.protocol == EvalProtocol::Viewpoint ? 1 : 50);
    o.eval.queryDependence.radius = o.queryRadius;
    o.eval.queryDependence.seed = o.eval.cluster.seed;
    o.eval.queryDependence.k = o.eval.cluster.k;
    // The query-dependence configurations ask the role's text side for the data's targets (its
    // table's names on data without a catalogue); left out when the role has no text side.
    const DataProfile profile(o.eval.data);
    const DataFolder folder = openDataFolder(o.eval.data);
    const auto split = folder.splits.find(o.eval.split);
    if (split != folder.splits.end() && !split->second.empty()) {
        const fs::path meta =
            featureDir(o.eval.data, split->second.front(), o.eval.encoder) / "meta.json";
        if (fs::exists(meta)) {
            const TextSide text(profile, readFeatureMeta(meta));
            o.eval.categories = profile.targetNames();
            if (o.eval.categories.empty() && text.table()) o.eval.categories = text.table()->names;
            if (!text.available()) o.eval.categories.clear();
            for (const std::string& c : o.eval.categories) o.eval.texts[c] = text.embed(c);
        }
    }
    const EvalReport report = evaluateField(o.eval);
    writeEvalReport(o.out, report);
    const std::string text = evalReportMarkdown(report);
    AtomicFileWriter w(md, false);
    w.write(text.data(), text.size());
    w.commit();
    fmt::print("{}", text);
    fmt::print("wrote {} and {} ({:.1f} s)\n", o.out.string(), md.string(), report.seconds);
}

void setup(CLI::App& root) {
    auto o = std::make_shared<Options>();
    auto* cmd = root.add_subcommand(
        "eval-field",
        "Predictive evaluation of trained fields on the val buildings: pointwise cosine "
        "similarity, cluster-based angular Wasserstein distance per configuration (base, "
        "base-sphere, aligned, aligned-original, aligned-sphere, aligned-shuffled, random, mean, "
        "train-mean, scene-sample, the ceiling empirical) and the fields' query dependence");
    FieldEvaluationOptions& e = o->eval;
    cmd->add_option("--data", e.data, "Data folder with extracted feature clouds")->required();
    cmd->add_option("--model", e.model,
                    "Trained field (.safetensors); with an alignment network it is the aligned "
                    "model, without one the base model")
        ->required();
    cmd->add_option("--base", e.base, "The base model (trained with --no-align)");
    cmd->add_option("--empirical", e.empirical,
                    "The empirical ceiling's table (proreff ceiling): the query-dependence "
                    "ceiling \"empirical\"; the ceiling of D runs with it (see --empirical-data)");
    cmd->add_option("--empirical-data", e.empiricalData,
                    "The data folder whose train split the ceiling of D (configuration "
                    "\"empirical\") looks up (default: --data)");
    addInt(*cmd, "--empirical-neighbours", e.neighbourField.neighbours, 1, 100000,
           "The ceiling of D: train points that stand in for a query")
        ->capture_default_str();
    addInt(*cmd, "--empirical-pool", o->empiricalPool, 0, kMaxCount,
           "The ceiling of D: train points searched for them (a seeded sample; 0: all)")
        ->capture_default_str();
    addReal(*cmd, "--empirical-tolerance", e.neighbourField.tolerance, 0, 10, true, false,
            "The ceiling of D: metres from a neighbour's offset point within which its "
            "observation's point counts")
        ->capture_default_str();
    cmd->add_flag("--allow-foreign-field", o->allowForeignField,
                  "Evaluate fields trained on another world or encoder (warns; refused otherwise)");
    cmd->add_option("--out", o->out, "Report (.json)")->required();
    cmd->add_option("--markdown", o->markdown, "Markdown table (default: beside --out, .md)");
    addChoice(*cmd, "--split", e.split, splitChoices(), "Split to evaluate on")
        ->capture_default_str();
    addCloudChoice(*cmd, "--encoder", e.encoder, "Feature clouds, by role (default dino)")
        ->capture_default_str();
    addChoice(*cmd, "--protocol", o->protocol, {"viewpoint", "building"},
              "Scenes of the distance evaluation: viewpoint (the paper's: one val "
              "viewpoint's points) or building (a whole val building)")
        ->capture_default_str();
    addInt(*cmd, "--scenes", e.cluster.scenes, 0, kMaxCount,
           "viewpoint protocol: a seeded sample of this many scenes (0: all)")
        ->capture_default_str();
    addInt(*cmd, "--queries", o->queries, 0, 1000000,
           "Queries per scene for the distance (default: 1 for viewpoint scenes, as the "
           "paper; 50 for building scenes)");
    addInt(*cmd, "--k", e.cluster.k, 1, 100000, "Clusters K")->capture_default_str();
    addReal(*cmd, "--radius", e.cluster.radius, 0, 1000, true, false,
            "GT radius (and sphere radius), metres")
        ->capture_default_str();
    addInt(*cmd, "--gt-cap", o->gtCap, 1, kMaxCount,
           "GT points per query at most (seeded subsample)")
        ->capture_default_str();
    addSeed(*cmd, "--seed", e.cluster.seed, "Seed of every draw")->capture_default_str();
    addInt(*cmd, "--points", e.pointwise.points, 1, 1000000,
           "Points N per viewpoint for the pointwise triplets")
        ->capture_default_str();
    addInt(*cmd, "--viewpoints", e.pointwise.viewpoints, 0, kMaxCount,
           "Val viewpoints for the pointwise evaluation at most (seeded; 0: all)")
        ->capture_default_str();
    addInt(*cmd, "--bins", e.bins, 1, 1000000, "Histogram bins over [-1, 1]")
        ->capture_default_str();
    addInt(*cmd, "--threads", e.threads, 1, kMaxThreads, "Threads")->capture_default_str();
    addReal(*cmd, "--query-radius", o->queryRadius, 0, 1000, true, false,
            "Sphere and neighbourhood radius of the query-dependence probes, metres")
        ->capture_default_str();
    addInt(*cmd, "--query-offsets", e.queryDependence.offsets, 1, 1000000,
           "Sphere offsets per query for the query-dependence probes")
        ->capture_default_str();
    cmd->callback([o] { run(*o); });
}

}  // namespace
PROREFF_VERB(eval_field, setup);
}  // namespace proreff::app
