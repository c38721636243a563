// Runs the built `proreff info` on real and broken connectivity data.
#include <gtest/gtest.h>

#include "tests/real_data.h"

#include "tests/common/scratch_dir.h"

#include <sys/wait.h>
#include "run_cli.h"

#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>

#include "core/world/connectivity.h"
#include "core/world/data_folder.h"
#include "core/world/floors.h"
#include "core/world/graph_stats.h"

using namespace proreff;
using proreff::test::quoted;
namespace fs = std::filesystem;

namespace {

const fs::path kRealDir = proreff::test::realDataDir() / "matterport_connectivity";

class InfoTest : public test::ScratchDirTest {
  protected:
    using Result = test::CliResult;

    Result runInfo(const std::string& args) { return test::runCli("info " + args, dir_); }
};

}  // namespace

TEST_F(InfoTest, JsonForOneRealFileMatchesTheLibrary) {
    PROREFF_REQUIRE_REAL_DATA();
    const fs::path file = kRealDir / "1pXnuDYAj8r_connectivity.json";
    const Result r = runInfo(quoted(file) + " --json");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    ASSERT_TRUE(j.is_array());
    ASSERT_EQ(j.size(), 1u);
    const auto& o = j[0];
    const auto viewpoints = readConnectivity(file);
    const GraphStats s = computeGraphStats("1pXnuDYAj8r", viewpoints, inferFloors(viewpoints));
    EXPECT_EQ(o.at("scan"), "1pXnuDYAj8r");
    EXPECT_EQ(o.at("viewpoints").get<int>(), s.viewpoints);
    EXPECT_EQ(o.at("included").get<int>(), s.included);
    EXPECT_EQ(o.at("edges").get<int>(), s.edges);
    EXPECT_EQ(o.at("components").get<int>(), 1);
    EXPECT_EQ(o.at("floors").get<int>(), 2);
    EXPECT_EQ(o.at("floor_source"), "inferred");
    EXPECT_DOUBLE_EQ(o.at("mean_edge").get<double>(), s.meanEdge);
    EXPECT_DOUBLE_EQ(o.at("median_degree").get<double>(), s.medianDegree);
    EXPECT_GT(o.at("mean_edge").get<double>(), 1.0);
    EXPECT_LT(o.at("mean_edge").get<double>(), 4.0);
    for (const char* key : {"p90_edge", "median_edge", "mean_degree", "mean_height"})
        EXPECT_TRUE(o.at(key).is_number()) << key;
}

TEST_F(InfoTest, FolderOfRealFilesGivesOneRowPerScanAndASummary) {
    PROREFF_REQUIRE_REAL_DATA();
    const Result json = runInfo(quoted(kRealDir) + " --json");
    ASSERT_EQ(json.exitCode, 0) << json.err;
    const auto j = nlohmann::json::parse(json.out);
    ASSERT_EQ(j.size(), 72u);
    int multiComponent = 0;
    for (const auto& o : j) {
        EXPECT_GE(o.at("floors").get<int>(), 1);
        EXPECT_LE(o.at("floors").get<int>(), 6);
        multiComponent += o.at("components").get<int>() > 1;
    }
    EXPECT_GT(multiComponent, 0);

    const Result table = runInfo(quoted(kRealDir));
    ASSERT_EQ(table.exitCode, 0) << table.err;
    EXPECT_NE(table.out.find("17DRP5sb8fy"), std::string::npos);
    EXPECT_NE(table.out.find("72 buildings"), std::string::npos);
    EXPECT_NE(table.out.find("floors per building: 1:"), std::string::npos);
}

TEST_F(InfoTest, DataFolderListsItsScans) {
    PROREFF_REQUIRE_REAL_DATA();
    const fs::path data = dir_ / "DATA";
    writeConnectivity(connectivityPath(data, "first"),
                      readConnectivity(kRealDir / "17DRP5sb8fy_connectivity.json"));
    writeConnectivity(connectivityPath(data, "second"),
                      readConnectivity(kRealDir / "8194nk5LbLH_connectivity.json"));
    writeScanList(scanListPath(data), {"second", "first"});
    const Result r = runInfo(quoted(data) + " --json");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    ASSERT_EQ(j.size(), 2u);
    EXPECT_EQ(j[0].at("scan"), "second");
    EXPECT_EQ(j[1].at("scan"), "first");
    EXPECT_EQ(j[1].at("included").get<int>(), 44);

    fs::remove(connectivityPath(data, "first"));
    const Result broken = runInfo(quoted(data));
    EXPECT_EQ(broken.exitCode, 1);
    EXPECT_NE(broken.err.find(connectivityPath(data, "first").string()), std::string::npos)
        << broken.err;
}

TEST_F(InfoTest, BrokenFileFailsNamingTheFile) {
    PROREFF_REQUIRE_REAL_DATA();
    const fs::path bad = dir_ / "broken_connectivity.json";
    {
        std::ifstream in(kRealDir / "17DRP5sb8fy_connectivity.json");
        std::stringstream s;
        s << in.rdbuf();
        std::ofstream(bad) << s.str().substr(0, 5000);  // truncated
    }
    const Result r = runInfo(quoted(bad) + " --json");
    EXPECT_NE(r.exitCode, 0);
    EXPECT_NE(r.err.find(bad.string()), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("invalid JSON"), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;

    const Result missing = runInfo(quoted(dir_ / "nope.json"));
    EXPECT_EQ(missing.exitCode, 1);
    EXPECT_NE(missing.err.find("nope.json"), std::string::npos) << missing.err;

    const Result empty = runInfo(quoted(dir_));  // a folder with no connectivity files
    EXPECT_EQ(empty.exitCode, 1);
    EXPECT_NE(empty.err.find(dir_.string()), std::string::npos) << empty.err;
}
