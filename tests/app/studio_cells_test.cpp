// The studio's cells colouring from the command line: its script lines and their errors (what it
// draws and scores is checked in-process: tests/studio/cells_inprocess_test.cpp).
#include <gtest/gtest.h>

#include <fstream>
#include <regex>

#include "cells_world.h"
#include "run_cli.h"

using namespace proreff;
using namespace proreff::test;
namespace fs = std::filesystem;

namespace {

class StudioCells : public ::testing::Test {
  protected:
    void SetUp() override { world_ = makeCellsWorld(dir_.path); }

    CliResult view(const std::string& script, bool field = true) {
        const fs::path file = dir_.path / "script.txt";
        std::ofstream(file) << script;
        return runCli("view --data " + quoted(world_.root) + " --size 480x320 " +
                          (field ? "--model " + quoted(world_.field) : "") + " --script " +
                          quoted(file),
                      dir_.path);
    }

    TempDir dir_{"studio_cells"};
    CellsWorld world_;
};

// A row of the cells table flies the camera to its cell (the script action the row click runs).
TEST_F(StudioCells, TheBestCellsRowFliesTheCameraThere) {
    // Where it flies is checked in-process
    // (StudioInProcess.TheBestCellsRowFliesTheCameraToItsCell); here the script line and its
    // errors.
    CliResult r = view("color cells\nquery kettle\nfly-to-cell 1\n");
    ASSERT_EQ(r.exitCode, 0) << r.err << r.out;
    EXPECT_TRUE(std::regex_search(
        r.out, std::regex(R"(flew to cell 1 at \((-?[0-9.]+), (-?[0-9.]+), (-?[0-9.]+)\))")))
        << r.out;
    r = view("color cells\nquery kettle\nfly-to-cell 9999\n");
    EXPECT_NE(r.exitCode, 0);
    EXPECT_NE(r.err.find("cells are scored at this level"), std::string::npos) << r.err;
    r = view("fly-to-cell 1\n");
    EXPECT_NE(r.exitCode, 0);
    EXPECT_NE(r.err.find("no cell scores"), std::string::npos) << r.err;
}

TEST_F(StudioCells, WithoutAFieldOrWithABadLevelTheScriptFails) {
    CliResult r = view("query kettle\ncolor cells\n", false);
    EXPECT_NE(r.exitCode, 0);
    EXPECT_NE(r.err.find("script.txt:2"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("needs a field"), std::string::npos) << r.err;
    r = view("query kettle\ncolor cells\nlevel 2\n");
    EXPECT_NE(r.exitCode, 0);
    EXPECT_NE(r.err.find("script.txt:3"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("0..1 (r = 0.1 m, r = 1.0 m)"), std::string::npos) << r.err;
    r = view("level one\n");
    EXPECT_NE(r.exitCode, 0);
    EXPECT_NE(r.err.find("not an integer"), std::string::npos) << r.err;
}

}  // namespace
