// Opening while the studio runs, end to end (`proreff view --script`): bad input fails naming
// the file and the script line, with a non-zero exit. What the studio opens (a data folder, a
// field, a run folder of `search`) and the dialog's drawing are tested in-process in
// tests/studio/studio_open_inprocess_test.cpp.
#include <gtest/gtest.h>

#include <fstream>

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
