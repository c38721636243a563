// The eval-field report: JSON round trip, the Markdown tables, the paired comparisons, and the
// whole evaluation on a tiny synthetic data folder, including its bad inputs.
#include <gtest/gtest.h>

#include "tests/common/scratch_dir.h"

#include "core/errors.h"
#include "core/eval/eval_report.h"
#include "core/eval/field_evaluation.h"
#include "core/field/field_io.h"
#include "eval_test_util.h"

using namespace proreff;
using namespace proreff::test;
namespace fs = std::filesystem;

namespace {

constexpr int kDim = 8;

EvalReport sampleReport() {
    EvalReport r;
    r.settings.data = "/data";
    r.settings.split = "val";
    r.settings.encoder = "synth-dino";
    r.settings.model = "/m.safetensors";
    r.settings.scans = {"a", "b"};
    r.settings.dim = 768;
    r.settings.seed = 4;
    r.settings.queries = 50;
    r.settings.k = 10;
    r.settings.radius = 3;
    r.settings.gtCap = 4000;
    r.settings.points = 200;
    ConfigResult p;
    p.config = "aligned";
    p.histogram = Histogram(-1, 1, 4);
    for (double v : {0.1, 0.6, 0.7}) p.histogram.add(v);
    p.stats = summaryStats({0.1, 0.6, 0.7});
    r.pointwise.push_back(p);
    for (auto [name, values] :
         std::vector<std::pair<std::string, std::vector<double>>>{{"aligned", {0.5, 0.7, 0.6}},
                                                                  {"base", {0.6, 0.8, 0.5}},
                                                                  {"random", {0.9, 1.0, 0.8}}}) {
        ConfigResult d;
        d.config = name;
        d.values = values;
        d.stats = summaryStats(values);
        r.distance.push_back(d);
    }
    r.comparisons = claimComparisons(r.distance);
    r.skipped.push_back({"mean", "no train scans"});
    r.queriesDrawn = 4;
    r.queriesSkippedFewGt = 1;
    r.pointwiseViewpoints = 2;
    r.pointwiseTriplets = 3;
    r.seconds = 1.5;
    return r;
}

class EvalReportTest : public ScratchDirTest {};

}  // namespace

TEST_F(EvalReportTest, ComparisonsArePairedOverQueries) {
    const EvalReport r = sampleReport();
    ASSERT_EQ(r.comparisons.size(), 3u);  // aligned-base, aligned-random, base-random
    const Comparison& c = r.comparisons[0];
    EXPECT_EQ(c.a, "aligned");
    EXPECT_EQ(c.b, "base");
    EXPECT_EQ(c.n, 3u);
    EXPECT_NEAR(c.meanDifference, (-0.1 - 0.1 + 0.1) / 3, 1e-12);
    EXPECT_NEAR(c.aLowerFraction, 2.0 / 3, 1e-12);
    EXPECT_TRUE(c.holds());
    EXPECT_EQ(r.comparisons[1].b, "random");
    EXPECT_DOUBLE_EQ(r.comparisons[1].aLowerFraction, 1.0);
    ConfigResult shorter = r.distance[1];
    shorter.values.pop_back();
    EXPECT_THROW(compareDistances(r.distance[0], shorter), UsageError);
}

TEST_F(EvalReportTest, JsonRoundTripAndMarkdown) {
    const EvalReport r = sampleReport();
    writeEvalReport(file("r.json"), r);
    const EvalReport back = readEvalReport(file("r.json"));
    EXPECT_EQ(back.settings.scans, r.settings.scans);
    EXPECT_EQ(back.settings.seed, 4u);
    EXPECT_EQ(back.settings.gtCap, 4000u);
    ASSERT_EQ(back.pointwise.size(), 1u);
    EXPECT_EQ(back.pointwise[0].histogram.counts, r.pointwise[0].histogram.counts);
    EXPECT_DOUBLE_EQ(back.pointwise[0].stats.median, 0.6);
    ASSERT_EQ(back.distance.size(), 3u);
    EXPECT_EQ(back.distance[2].config, "random");  // order kept
    EXPECT_EQ(back.distance[1].values, r.distance[1].values);
    EXPECT_EQ(back.comparisons.size(), 3u);
    EXPECT_DOUBLE_EQ(back.comparisons[0].meanDifference, r.comparisons[0].meanDifference);
    EXPECT_EQ(back.skipped.size(), 1u);
    EXPECT_EQ(back.queriesSkippedFewGt, 1u);
    EXPECT_EQ(evalReportJson(back), evalReportJson(r));

    const std::string md = evalReportMarkdown(r);
    EXPECT_NE(md.find("| aligned | 0.6000 | 0.1000 | 0.6000 | 3 |"), std::string::npos) << md;
    EXPECT_NE(md.find("| aligned | base | -0.0333 |"), std::string::npos) << md;
    EXPECT_NE(md.find("skipped `mean`: no train scans"), std::string::npos) << md;
    EXPECT_NE(md.find("3 of 4 drawn queries"), std::string::npos) << md;

    writeBytes("bad.json", "{\"format\": \"something else\"}");
    EXPECT_THROW(readEvalReport(file("bad.json")), DataError);
    writeBytes("trunc.json", evalReportJson(r).substr(0, 100));
    try {
        readEvalReport(file("trunc.json"));
        FAIL();
    } catch (const DataError& e) {
        EXPECT_EQ(e.path(), file("trunc.json").string());
    }
    EXPECT_THROW(readEvalReport(file("absent.json")), DataError);
}

TEST_F(EvalReportTest, WholeEvaluationOnATinyFolderAndItsBadInputs) {
    const fs::path data = dir_ / "data";
    writeDataFolder(data, {"train0"}, {"val0"});
    std::mt19937 rng(1);
    writeCloud(featureDir(data, "train0", "synth-dino"), kDim, 2,
               twoRegionScene(kDim, 40, 160, axis(kDim, 2), axis(kDim, 1), rng));
    writeCloud(featureDir(data, "val0", "synth-dino"), kDim, 2,
               twoRegionScene(kDim, 80, 240, axis(kDim, 0), axis(kDim, 1), rng));
    FieldModel field(kDim, 2);
    AlignModel align(kDim, 3);
    saveField(file("aligned.safetensors"), field, &align, {});
    saveField(file("base.safetensors"), constantField(axis(kDim, 0)), nullptr, {});

    FieldEvaluationOptions o;
    o.data = data;
    o.model = file("aligned.safetensors");
    o.base = file("base.safetensors");
    o.pointwise.points = 6;
    o.cluster.queries = 4;
    o.cluster.k = 3;
    o.cluster.radius = 1.5f;
    o.cluster.threads = o.threads = 1;
    o.progress = false;
    const EvalReport r = evaluateField(o);
    ASSERT_EQ(r.skipped.size(), 1u);  // no target categories given: no query dependence
    EXPECT_EQ(r.skipped[0].config, "query-dependence");
    EXPECT_FALSE(r.queryDependence.has_value());
    ASSERT_EQ(r.pointwise.size(), 4u);  // base, aligned, aligned-original, train-mean
    EXPECT_EQ(r.pointwise[0].config, "base");
    EXPECT_EQ(r.pointwise[0].histogram.total(), r.pointwiseTriplets);
    ASSERT_EQ(r.distance.size(), 10u);
    for (const ConfigResult& d : r.distance)
        EXPECT_EQ(d.stats.n, r.queriesDrawn - r.queriesSkippedFewGt);
    EXPECT_EQ(r.settings.scans, (std::vector<std::string>{"val0"}));
    EXPECT_EQ(evalReportJson(evaluateField(o)).substr(0, 200), evalReportJson(r).substr(0, 200));
    EXPECT_EQ(r.distanceOf("empirical"), nullptr);  // not asked for

    // The ceiling of D looks up the train split of --empirical-data (here the folder itself),
    // records how, and says how much of the GT it covered.
    o.empiricalData = data;
    o.neighbourField.neighbours = 3;
    o.neighbourField.tolerance = 0.5f;
    const EvalReport ceiling = evaluateField(o);
    ASSERT_NE(ceiling.distanceOf("empirical"), nullptr);
    EXPECT_EQ(ceiling.distanceOf("empirical")->stats.n, r.queriesDrawn - r.queriesSkippedFewGt);
    EXPECT_EQ(ceiling.settings.empiricalData, data.string());
    EXPECT_EQ(ceiling.settings.empiricalPool, 200u);  // every train point: fewer than the pool
    EXPECT_EQ(ceiling.settings.empiricalNeighbours, 3);
    EXPECT_GT(ceiling.empiricalCoverage, 0.0);
    EXPECT_LE(ceiling.empiricalCoverage, 1.0);
    const EvalReport back = parseEvalReport(evalReportJson(ceiling), "ceiling");
    EXPECT_EQ(back.settings.empiricalData, data.string());
    EXPECT_FLOAT_EQ(back.settings.empiricalTolerance, 0.5f);
    EXPECT_DOUBLE_EQ(back.empiricalCoverage, ceiling.empiricalCoverage);
    EXPECT_NE(evalReportMarkdown(ceiling).find("`empirical` is the ceiling"), std::string::npos);
    bool compared = false;
    for (const Comparison& c : ceiling.comparisons)
        compared |= c.a == "aligned" && c.b == "empirical";
    EXPECT_TRUE(compared);
    // A folder without train scans: skipped, saying which folder and what to give.
    const fs::path valOnly = dir_ / "val-only";
    writeDataFolder(valOnly, {}, {"val0"});
    o.empiricalData = valOnly;
    const EvalReport none = evaluateField(o);
    EXPECT_EQ(none.distanceOf("empirical"), nullptr);
    bool said = false;
    for (const SkippedConfig& k : none.skipped)
        said |= k.config == "empirical" && k.why.find("--empirical-data") != std::string::npos &&
                k.why.find("val-only") != std::string::npos;
    EXPECT_TRUE(said);
    o.empiricalData.clear();

    // Only the aligned model: base is skipped and said so.
    o.base.clear();
    const EvalReport alone = evaluateField(o);
    ASSERT_EQ(alone.skipped.size(), 3u);  // base, base-sphere, query-dependence
    EXPECT_EQ(alone.skipped[0].config, "base");
    EXPECT_EQ(alone.skipped[1].config, "base-sphere");
    EXPECT_EQ(alone.distanceOf("base"), nullptr);
    EXPECT_NE(alone.distanceOf("aligned-sphere"), nullptr);

    // A model of another E names the model and the clouds.
    saveField(file("wide.safetensors"), FieldModel(kDim + 4, 1), nullptr, {});
    o.model = file("wide.safetensors");
    try {
        evaluateField(o);
        FAIL();
    } catch (const DataError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("wide.safetensors"), std::string::npos) << what;
        EXPECT_NE(what.find("12"), std::string::npos) << what;
        EXPECT_NE(what.find("dino feature clouds"), std::string::npos) << what;
    }
    o.model = file("absent.safetensors");
    EXPECT_THROW(evaluateField(o), DataError);
    o.model = file("aligned.safetensors");
    o.split = "test";  // no scenes_test.txt
    try {
        evaluateField(o);
        FAIL();
    } catch (const DataError& e) {
        EXPECT_NE(std::string(e.what()).find("scenes_test.txt"), std::string::npos) << e.what();
    }
    o.split = "val";
    o.encoder = "synth-clip";  // never extracted
    try {
        evaluateField(o);
        FAIL();
    } catch (const DataError& e) {
        EXPECT_NE(e.path().find("features/clip"), std::string::npos) << e.what();
    }
}
