// Every verb's options are validated while parsing, before anything is written: a bad value
// exits 1 (not CLI11's 105-114) with a message naming the option.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "run_cli.h"

using namespace proreff::test;
namespace fs = std::filesystem;

TEST(OptionChecks, BadValuesExitOneNamingTheOptionAndWriteNothing) {
    const TempDir dir("options");
    const fs::path out = dir.path / "out";
    // Inputs need not exist: the options are refused before any file is read.
    const std::string search = "search --data " + quoted(dir.path / "data") + " --challenges " +
                               quoted(dir.path / "c.json") + " --agents bfs --out " + quoted(out);
    const std::string challenges =
        "challenges --data " + quoted(dir.path / "data") + " --out " + quoted(out / "c.json");
    const std::string train =
        "train --data " + quoted(dir.path / "data") + " --out " + quoted(out / "m.safetensors");
    const fs::path session = dir.path / "s.jsonl";  // human-export checks it exists first
    std::ofstream(session) << "";
    const std::vector<std::pair<std::string, std::string>> cases = {
        {search + " --tau nan", "--tau"},
        {search + " --tau 2", "--tau"},
        {search + " --tau -1", "--tau"},
        {search + " --tau inf", "--tau"},
        {search + " --tau-stop 2", "--tau-stop"},
        {search + " --max-steps -1", "--max-steps"},
        {search + " --max-steps 0", "--max-steps"},
        {search + " --radii -1", "--radii"},
        {search + " --radii 0", "--radii"},
        {search + " --radii 1,0.1", "--radii"},
        {search + " --cluster-sample-cap 0", "--cluster-sample-cap"},
        {search + " --cluster-sample-cap 5", "--cluster-sample-cap"},
        {search + " --sphere-offsets 3", "--sphere-offsets"},
        {search + " --cell-visited-share 0", "--cell-visited-share"},
        {search + " --seed -1", "--seed: '-1'"},
        {search + " --seeds 1,-2", "--seeds: '-2'"},
        {search + " --seeds +2", "--seeds: '+2'"},
        {search + " --seed 1 --seeds 2", "excludes"},
        {search + " --threads 0", "--threads"},
        {challenges + " --goal-distance 0", "--goal-distance"},
        {challenges + " --per-building 0", "--per-building"},
        {challenges + " --multi-floor-share nan", "--multi-floor-share"},
        {challenges + " --seed -1", "--seed: '-1'"},
        {challenges + " --tau-stop 1", "--tau-stop"},
        {train + " --seed -1", "--seed: '-1'"},
        {train + " --lr nan", "--lr"},
        {train + " --lr 0", "--lr"},
        {train + " --jitter -0.1", "--jitter"},
        {train + " --points 1", "--points"},
        {train + " --checkpoint-minutes inf", "--checkpoint-minutes"},
        {train + " --threads -2", "--threads"},
        {"generate --preset tiny --out " + quoted(out) + " --seed -1", "--seed: '-1'"},
        {"generate --preset tiny --out " + quoted(out) + " --encoder-noise nan", "--encoder-noise"},
        {"generate --preset tiny --out " + quoted(out) + " --prior-strength -1",
         "--prior-strength"},
        {"generate --preset tiny --out " + quoted(out) + " --distractor-rate 2",
         "--distractor-rate"},
        {"eval-field --data " + quoted(dir.path) + " --model " + quoted(dir.path / "m") +
             " --seed -1",
         "--seed: '-1'"},
        {"eval-field --data " + quoted(dir.path) + " --model " + quoted(dir.path / "m") +
             " --out " + quoted(out / "r.json") + " --k 0",
         "--k"},
        {"eval-field --data " + quoted(dir.path) + " --model " + quoted(dir.path / "m") +
             " --out " + quoted(out / "r.json") + " --radius nan",
         "--radius"},
        {"eval-field --data " + quoted(dir.path) + " --model " + quoted(dir.path / "m") +
             " --out " + quoted(out / "r.json") + " --threads 0",
         "--threads"},
        {"export-cloud --data " + quoted(dir.path) + " --out " + quoted(out / "c.ply") +
             " --radius -1",
         "--radius"},
        {"export-cloud --data " + quoted(dir.path) + " --out " + quoted(out / "c.ply") +
             " --pick -3",
         "--pick"},
        {"extract --data " + quoted(dir.path) + " --grid -2", "--grid"},
        {"extract --data " + quoted(dir.path) + " --threads -1", "--threads"},
        {"calibration --data " + quoted(dir.path) + " --tau 1.5", "--tau"},
        {"calibration --data " + quoted(dir.path) + " --spins -2", "--spins"},
        {"calibration --data " + quoted(dir.path) + " --max-images -5", "--max-images"},
        {"cluster-distance a.npy b.npy --k 0", "--k"},
        {"cluster-distance a.npy b.npy --sample-cap -1", "--sample-cap"},
        {"figures --data " + quoted(dir.path) + " --out " + quoted(out) + " --width 0", "--width"},
        {"figures --data " + quoted(dir.path) + " --out " + quoted(out) + " --radius nan",
         "--radius"},
        {"figures --data " + quoted(dir.path) + " --out " + quoted(out) + " --max-steps 0",
         "--max-steps"},
        {"human-export " + quoted(session) + " --data " + quoted(dir.path) +
             " --challenges c.json --out " + quoted(out / "e.jsonl") + " --tau-stop 0",
         "--tau-stop"},
        {search + " --bogus", "--bogus"},
    };
    for (const auto& [args, option] : cases) {
        const CliResult r = runCli(args, dir.path);
        EXPECT_EQ(r.exitCode, 1) << args << "\n" << r.err;
        EXPECT_NE(r.err.find(option), std::string::npos) << args << "\n" << r.err;
        EXPECT_FALSE(fs::exists(out)) << args;
    }
    const CliResult help = runCli("search --help", dir.path);
    EXPECT_EQ(help.exitCode, 0);
    EXPECT_NE(help.out.find("--seeds"), std::string::npos);
}
