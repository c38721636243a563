// `proreff figures --sensitivity RUNS...` on hand-made run folders (run.json + table.json).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "core/io/file_bytes.h"
#include "run_cli.h"

namespace proreff {
namespace {

namespace fs = std::filesystem;
using test::quoted;
using test::runCli;

/// A run folder whose world has the given knobs and whose Table I has two agents.
fs::path fakeRun(const fs::path& root, const std::string& name, double noise, double prior,
                 double randomSpl, double proreffSpl) {
    const fs::path dir = root / name;
    fs::create_directories(dir);
    const nlohmann::json run{
        {"seed", 1},
        {"encoder_knobs",
         {{"noise_scale", noise}, {"prior_strength", prior}, {"distractor_rate", 0.004}}}};
    writeFileAtomic(dir / "run.json", run.dump());
    const auto row = [](const char* agent, const char* label, double spl) {
        return nlohmann::json{{"agent", agent}, {"label", label}, {"spl", spl}, {"sr", spl}};
    };
    const nlohmann::json table{
        {"table1",
         {{"tau", 0.3},
          {"rows", {row("random", "Random", randomSpl), row("proreff", "ProReFF", proreffSpl)}}}}};
    writeFileAtomic(dir / "table.json", table.dump());
    return dir;
}

TEST(SensitivityFigure, OnePanelPerKnobTheRunsVary) {
    test::TempDir tmp("sensitivity");
    std::string runs;
    runs += quoted(fakeRun(tmp.path, "noise-0.5", 0.5, 1, 0.2, 0.6)) + " ";
    runs += quoted(fakeRun(tmp.path, "noise-1", 1, 1, 0.2, 0.5)) + " ";
    runs += quoted(fakeRun(tmp.path, "noise-2", 2, 1, 0.2, 0.3)) + " ";
    const std::string oneKnob = runs;
    runs += quoted(fakeRun(tmp.path, "prior-0", 1, 0, 0.2, 0.4)) + " ";
    runs += quoted(fakeRun(tmp.path, "prior-2", 1, 2, 0.2, 0.45));
    const fs::path out = tmp.path / "fig";
    const auto r = runCli("figures --sensitivity " + runs + " --out " + quoted(out), tmp.path);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const cv::Mat both = cv::imread((out / "sensitivity.png").string());
    ASSERT_FALSE(both.empty());
    EXPECT_EQ(both.cols, 2 * 720 + 300);  // noise and prior panels side by side, the legend
    EXPECT_EQ(both.rows, 520);

    const auto one = runCli("figures --sensitivity " + oneKnob + " --out " + quoted(out), tmp.path);
    ASSERT_EQ(one.exitCode, 0) << one.err;
    EXPECT_EQ(cv::imread((out / "sensitivity.png").string()).cols, 720 + 300);
}

TEST(SensitivityFigure, ClearErrorsForRunsThatCannotMakeIt) {
    test::TempDir tmp("sensitivity_bad");
    const fs::path a = fakeRun(tmp.path, "a", 1, 1, 0.2, 0.5);
    const auto same = runCli("figures --sensitivity " + quoted(a) + " " + quoted(a) + " --out " +
                                 quoted(tmp.path / "fig"),
                             tmp.path);
    EXPECT_EQ(same.exitCode, 1);
    EXPECT_NE(same.err.find("no knob takes two values"), std::string::npos) << same.err;

    const fs::path broken = tmp.path / "broken";
    fs::create_directories(broken);
    writeFileAtomic(broken / "run.json", "{}");
    const auto missing = runCli("figures --sensitivity " + quoted(a) + " " + quoted(broken) +
                                    " --out " + quoted(tmp.path / "fig"),
                                tmp.path);
    EXPECT_EQ(missing.exitCode, 1);
    EXPECT_NE(missing.err.find("table.json"), std::string::npos) << missing.err;
}

}  // namespace
}  // namespace proreff
