// Opening while the studio runs (the file dialog's open-data / open-field / open-runs): a studio
// started empty opens a data folder, a field, and (on the tiny world) a run folder of `search`;
// bad input fails naming the file and the script line; the dialog itself draws headlessly.
#include <gtest/gtest.h>

#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "run_cli.h"
#include "studio_world.h"

using namespace proreff;
using namespace proreff::test;
namespace fs = std::filesystem;

namespace {

class StudioOpen : public ::testing::Test {
  protected:
    void SetUp() override {
        world_ = makeStudioWorld(dir_.path / "data");
        writeRandomField(out("field.safetensors"));
    }

    /// `proreff view` with no --data (unless extra gives it) running the script text.
    CliResult view(const std::string& script, const std::string& extra = "") {
        const fs::path file = dir_.path / "script.txt";
        std::ofstream(file) << script;
        return runCli("view --size 480x320 " + extra + " --script " + quoted(file), dir_.path);
    }

    fs::path out(const std::string& name) const { return dir_.path / name; }

    TempDir dir_{"studio_open"};
    StudioWorld world_;
};

}  // namespace

TEST_F(StudioOpen, AnEmptyStudioOpensDataThenAField) {
    const CliResult r = view("open-data " + world_.root.string() + "\nquery kettle\nopen-field " +
                             out("field.safetensors").string() + "\ncolor prediction\n");
    ASSERT_EQ(r.exitCode, 0) << r.err << r.out;
    EXPECT_NE(r.out.find("scan " + world_.scan + ": 2 viewpoints"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("query kettle: max similarity"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("field " + out("field.safetensors").string()), std::string::npos) << r.out;
    // Without the field, colouring by prediction is refused: the field did load.
    const CliResult none = view("open-data " + world_.root.string() + "\ncolor prediction\n");
    EXPECT_NE(none.exitCode, 0);
}

TEST(StudioOpenRuns, AnEmptyStudioOpensTheDataThenARunFolderOfSearch) {
    TempDir dir("studio_open_runs");
    const fs::path data = dir.path / "data", runs = dir.path / "runs";
    makeTinyWorld(data, dir.path);
    if (HasFatalFailure()) return;
    makeTinyChallenges(data, dir.path / "c.json", dir.path);
    if (HasFatalFailure()) return;
    const CliResult c =
        runCli("search --data " + quoted(data) + " --challenges " + quoted(dir.path / "c.json") +
                   " --agents bfs,dfs --seed 1 --out " + quoted(runs),
               dir.path);
    ASSERT_EQ(c.exitCode, 0) << c.err;
    std::ofstream(dir.path / "s.txt")
        << "open-data " << data.string() << "\nopen-runs " << runs.string() << "\nrun\n";
    const CliResult r =
        runCli("view --size 480x320 --script " + quoted(dir.path / "s.txt"), dir.path);
    ASSERT_EQ(r.exitCode, 0) << r.err << r.out;
    EXPECT_NE(r.out.find("agents: challenge"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find(" bfs path "), std::string::npos) << r.out;
    EXPECT_NE(r.out.find(" dfs path "), std::string::npos) << r.out;
}

TEST_F(StudioOpen, BadInputFailsNamingTheFileAndScriptLine) {
    const CliResult missing = view("open-data " + out("nowhere").string() + "\n");
    EXPECT_NE(missing.exitCode, 0);
    EXPECT_NE(missing.err.find("script.txt:1"), std::string::npos) << missing.err;
    EXPECT_NE(missing.err.find(out("nowhere").string()), std::string::npos) << missing.err;

    std::ofstream(out("bad.safetensors")) << "not a safetensors file";
    const CliResult badField = view("open-field " + out("field.safetensors").string() +
                                        "\nopen-field " + out("bad.safetensors").string() + "\n",
                                    "--data " + quoted(world_.root));
    EXPECT_NE(badField.exitCode, 0);
    EXPECT_NE(badField.err.find("script.txt:2"), std::string::npos) << badField.err;
    EXPECT_NE(badField.err.find("bad.safetensors"), std::string::npos) << badField.err;

    const CliResult runsFirst = view("open-runs " + out("runs").string() + "\n");
    EXPECT_NE(runsFirst.exitCode, 0);
    EXPECT_NE(runsFirst.err.find("open a data folder before a run folder"), std::string::npos)
        << runsFirst.err;
    const CliResult kind = view("dialog photos\n");
    EXPECT_NE(kind.exitCode, 0);
    EXPECT_NE(kind.err.find("expected data, field, base or runs, got 'photos'"), std::string::npos)
        << kind.err;
}

TEST_F(StudioOpen, TheFileDialogDrawsTheFolderListing) {
    const fs::path with = out("dialog.png"), without = out("plain.png");
    const CliResult r = view("screenshot " + without.string() + "\ndialog data " +
                             world_.root.string() + "\nscreenshot " + with.string() + "\n");
    ASSERT_EQ(r.exitCode, 0) << r.err << r.out;
    const cv::Mat a = cv::imread(with.string()), b = cv::imread(without.string());
    ASSERT_FALSE(a.empty());
    ASSERT_EQ(a.size(), b.size());
    cv::Mat diff;
    cv::absdiff(a, b, diff);
    EXPECT_GT(cv::countNonZero(diff.reshape(1) > 30), 2000) << "the dialog changed few pixels";
}
