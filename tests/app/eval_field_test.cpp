// proreff eval-field and proreff figures --eval / --qualitative on the tiny world: a 1-epoch
// aligned and base model, the report and the Markdown table, the three figures, and bad input.
#include <gtest/gtest.h>

#include <set>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "run_cli.h"

using namespace proreff::test;
namespace fs = std::filesystem;

namespace {

class EvalFieldCli : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        dir_ = new TempDir("eval_field");
        data_ = dir_->path / "data";
        makeTinyWorld(data_, dir_->path, "--encoder synth-dino");
        if (HasFatalFailure()) return;
        for (const char* extra : {"", "--no-align"}) {
            const fs::path out = dir_->path / (std::string(extra).empty() ? "aligned.safetensors"
                                                                          : "base.safetensors");
            const CliResult t =
                runCli("train --data " + quoted(data_) + " --val-points 24 --out " + quoted(out) +
                           " --epochs 1 --points 16 --max-viewpoints 3 "
                           "--threads 2 --lr 1e-3 " +
                           extra,
                       dir_->path);
            ASSERT_EQ(t.exitCode, 0) << t.err;
        }
    }
    static void TearDownTestSuite() { delete dir_; }

    static CliResult evalField(const std::string& args) {
        return runCli("eval-field --data " + quoted(data_) +
                          " --queries 4 --points 12 --viewpoints 3 --k 4 --threads 2 " + args,
                      dir_->path);
    }
    static fs::path model(const char* name) { return dir_->path / name; }

    static TempDir* dir_;
    static fs::path data_;
};

TempDir* EvalFieldCli::dir_ = nullptr;
fs::path EvalFieldCli::data_;

}  // namespace

TEST_F(EvalFieldCli, WritesTheReportTheTableAndTheFigures) {
    const fs::path report = dir_->path / "out" / "report.json";
    const CliResult r = evalField("--model " + quoted(model("aligned.safetensors")) + " --base " +
                                  quoted(model("base.safetensors")) + " --out " + quoted(report));
    ASSERT_EQ(r.exitCode, 0) << r.err << r.out;
    EXPECT_NE(r.out.find("| aligned-sphere |"), std::string::npos) << r.out;
    const auto j = nlohmann::json::parse(slurpFile(report));
    for (const char* c : {"base", "base-sphere", "aligned", "aligned-original", "aligned-sphere",
                          "aligned-shuffled", "random", "mean", "train-mean", "scene-sample"})
        EXPECT_TRUE(j.at("distance").at("configs").contains(c)) << c;
    EXPECT_EQ(j.at("settings").at("protocol"), "viewpoint");
    EXPECT_GT(j.at("distance").at("scenes").get<size_t>(), 1u);  // every val viewpoint
    const auto& base = j.at("distance").at("configs").at("base");
    ASSERT_EQ(base.at("centroid_terms").size(), base.at("values").size());
    for (size_t i = 0; i < base.at("values").size(); ++i)
        EXPECT_NEAR(
            base.at("centroid_terms")[i].get<double>() + base.at("spread_terms")[i].get<double>(),
            base.at("values")[i].get<double>(), 1e-9);
    // The tiny world is SynthHouse: its target categories probe the fields' query dependence.
    const auto& qd = j.at("query_dependence");
    EXPECT_GE(qd.at("categories").size(), 2u);
    std::set<std::string> rows;
    for (const auto& row : qd.at("rows"))
        rows.insert(row.at("config").get<std::string>() + "/" + row.at("query").get<std::string>());
    for (const char* row : {"base-sphere/text", "aligned-sphere/image", "query/text"})
        EXPECT_TRUE(rows.count(row)) << row;
    for (const char* c : {"base", "aligned", "aligned-original"}) {
        const auto& p = j.at("pointwise").at("configs").at(c);
        EXPECT_GT(p.at("n").get<size_t>(), 0u) << c;
        EXPECT_EQ(p.at("histogram").at("counts").size(), 100u);
    }
    EXPECT_TRUE(j.at("skipped").empty());
    const std::string md = slurpFile(dir_->path / "out" / "report.md");
    EXPECT_NE(md.find("| configuration | mean | std | median | n |"), std::string::npos) << md;
    EXPECT_NE(md.find("centroid term"), std::string::npos) << md;
    EXPECT_NE(md.find("**Query dependence**"), std::string::npos) << md;

    const fs::path figs = dir_->path / "figs";
    const CliResult f =
        runCli("figures --eval " + quoted(report) + " --out " + quoted(figs), dir_->path);
    ASSERT_EQ(f.exitCode, 0) << f.err;
    for (const char* name : {"eval_cosine_distributions.png", "eval_distance_bars.png"}) {
        const cv::Mat img = cv::imread((figs / name).string());
        ASSERT_FALSE(img.empty()) << name;
        cv::Scalar mean, sd;
        cv::meanStdDev(img, mean, sd);
        EXPECT_GT(sd[0] + sd[1] + sd[2], 10.0) << name << " is blank";
    }
    EXPECT_FALSE(fs::exists(figs / "building_overview.png"));  // --eval draws only its figures

    // The UMAP figure: ground truth, base and aligned side by side; the map of a cloud alone.
    const CliResult u = runCli("figures --umap --data " + quoted(data_) + " --model " +
                                   quoted(model("aligned.safetensors")) + " --base " +
                                   quoted(model("base.safetensors")) + " --out " + quoted(figs),
                               dir_->path);
    ASSERT_EQ(u.exitCode, 0) << u.err;
    const cv::Mat umap = cv::imread((figs / "umap.png").string());
    ASSERT_FALSE(umap.empty());
    EXPECT_GE(umap.cols, 3 * 560);
    const CliResult cloudMap =
        runCli("figures --umap --data " + quoted(data_) + " --out " + quoted(figs), dir_->path);
    ASSERT_EQ(cloudMap.exitCode, 0) << cloudMap.err;
    bool found = false;
    for (const auto& e : fs::directory_iterator(figs))
        found |= e.path().filename().string().starts_with("umap_");
    EXPECT_TRUE(found);

    const CliResult q = runCli("figures --data " + quoted(data_) + " --qualitative --model " +
                                   quoted(model("aligned.safetensors")) + " --base " +
                                   quoted(model("base.safetensors")) + " --out " + quoted(figs),
                               dir_->path);
    ASSERT_EQ(q.exitCode, 0) << q.err;
    const cv::Mat img = cv::imread((figs / "eval_qualitative.png").string());
    ASSERT_FALSE(img.empty());
    EXPECT_GT(img.cols, 4 * 640);  // four panels and the colour bar
}

TEST_F(EvalFieldCli, OnlyABaseModelSkipsTheAlignedConfigurations) {
    const fs::path report = dir_->path / "base_only.json";
    const CliResult r = evalField("--model " + quoted(model("base.safetensors")) + " --out " +
                                  quoted(report) + " --markdown " + quoted(dir_->path / "b.md"));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto j = nlohmann::json::parse(slurpFile(report));
    EXPECT_TRUE(j.at("distance").at("configs").contains("base"));
    EXPECT_FALSE(j.at("distance").at("configs").contains("aligned"));
    EXPECT_EQ(j.at("skipped").size(), 4u);  // aligned, -original, -sphere, -shuffled
    EXPECT_NE(r.out.find("skipped `aligned`"), std::string::npos) << r.out;
    EXPECT_TRUE(fs::exists(dir_->path / "b.md"));
}

TEST_F(EvalFieldCli, BadInputIsNamed) {
    const CliResult missing = evalField("--model " + quoted(model("absent.safetensors")) +
                                        " --out " + quoted(dir_->path / "x.json"));
    EXPECT_NE(missing.exitCode, 0);
    EXPECT_NE(missing.err.find("absent.safetensors"), std::string::npos) << missing.err;
    const CliResult split = evalField("--model " + quoted(model("aligned.safetensors")) +
                                      " --split nosuch --out " + quoted(dir_->path / "x.json"));
    EXPECT_NE(split.exitCode, 0);
    // Refused while parsing: a split is train, val or test.
    EXPECT_NE(split.err.find("--split: 'nosuch' is not one of train, val, test"), std::string::npos)
        << split.err;
    const CliResult clouds =
        evalField("--model " + quoted(model("aligned.safetensors")) +
                  " --encoder synth-clip --out " + quoted(dir_->path / "x.json"));
    EXPECT_NE(clouds.exitCode, 0);
    EXPECT_NE(clouds.err.find("no clip feature cloud"), std::string::npos) << clouds.err;
    // A K no scene can give: an error, not a report of zeros.
    const CliResult bigK = runCli("eval-field --data " + quoted(data_) + " --model " +
                                      quoted(model("aligned.safetensors")) +
                                      " --queries 4 --points 12 --viewpoints 3 --k 100000 --out " +
                                      quoted(dir_->path / "k.json"),
                                  dir_->path);
    EXPECT_EQ(bigK.exitCode, 1);
    EXPECT_NE(bigK.err.find("--k is too large"), std::string::npos) << bigK.err;
    EXPECT_FALSE(fs::exists(dir_->path / "k.json"));
    // A field that does not say it was trained on this world is refused before any work.
    writeRandomField(dir_->path / "foreign.safetensors");
    const CliResult foreign = evalField("--model " + quoted(dir_->path / "foreign.safetensors") +
                                        " --out " + quoted(dir_->path / "f.json"));
    EXPECT_EQ(foreign.exitCode, 1);
    EXPECT_NE(foreign.err.find("does not fit"), std::string::npos) << foreign.err;
    EXPECT_NE(foreign.err.find("--allow-foreign-field"), std::string::npos) << foreign.err;
    EXPECT_FALSE(fs::exists(dir_->path / "f.json"));
    const CliResult report = runCli("figures --eval " + quoted(dir_->path / "nothing.json") +
                                        " --out " + quoted(dir_->path / "f"),
                                    dir_->path);
    EXPECT_NE(report.exitCode, 0);
    EXPECT_NE(report.err.find("nothing.json"), std::string::npos) << report.err;
}
