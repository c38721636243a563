// `proreff bench studio` prints one JSON line: each action's UI-thread and finished times on the
// studio's hand-made world, and refuses a folder that is not a data folder.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "run_cli.h"
#include "studio_world.h"

using namespace proreff;
using namespace proreff::test;

namespace {

TEST(BenchStudio, PrintsEachActionsUiAndFinishedTimes) {
    TempDir dir("bench_studio");
    const StudioWorld world = makeStudioWorld(dir.path / "data");
    const CliResult r = runCli(
        "bench studio --data " + quoted(world.root) + " --query kettle --width 320 --height 200",
        dir.path);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    ASSERT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j.at("bench"), "studio");
    EXPECT_EQ(j.at("points").get<size_t>(), world.points);
    const auto& actions = j.at("actions");
    ASSERT_EQ(actions.size(), 6u);  // no model: no cells, no prediction
    EXPECT_EQ(actions[0].at("action"), "query kettle");
    double worst = 0;
    for (const auto& a : actions) {
        const double ui = a.at("ui_ms").get<double>(), done = a.at("done_ms").get<double>();
        EXPECT_GT(ui, 0.0);
        EXPECT_GE(done, ui);  // done includes the UI part
        worst = std::max(worst, ui);
    }
    EXPECT_DOUBLE_EQ(j.at("worst_ui_ms").get<double>(), worst);
    EXPECT_NE(r.err.find("query kettle: max similarity"), std::string::npos) << r.err;
}

TEST(BenchStudio, ANonDataFolderFailsNamingIt) {
    TempDir dir("bench_studio_bad");
    const CliResult r = runCli("bench studio --data " + quoted(dir.path), dir.path);
    EXPECT_NE(r.exitCode, 0);
    EXPECT_NE(r.err.find(dir.path.string()), std::string::npos) << r.err;
}

}  // namespace
