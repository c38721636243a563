// The checked option API (app/option_checks.h) and issue 26's option failures, each reproduced
// as found and now refused while parsing: exit 1, a message naming the option, nothing written.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "app/option_checks.h"
#include "app/studio/studio_script.h"
#include "cli_fork.h"
#include "core/errors.h"

using namespace proreff;
using namespace proreff::app;
using namespace proreff::test;
namespace fs = std::filesystem;

namespace {

/// Expects `proreff ARGS` to exit 1 with `needle` in its stderr, writing nothing.
void expectRefused(const std::vector<std::string>& args, const std::string& needle) {
    std::string line;
    for (const std::string& a : args) line += "'" + a + "' ";
    const auto t0 = std::chrono::steady_clock::now();
    const ForkResult r = forkCli(args);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_EQ(r.exitCode, 1) << line << "\n" << r.err;
    EXPECT_NE(r.err.find(needle), std::string::npos) << line << "\n" << r.err;
    EXPECT_TRUE(r.wroteNothing) << line;
    EXPECT_LT(seconds, 5) << line << " is refused while parsing, not after running";
}

/// The message of validator `v` on `text` ("" when accepted), and the text as rewritten.
std::string check(const CLI::Validator& v, std::string& text) {
    return v(text);
}

std::string check(const CLI::Validator& v, const std::string& text) {
    std::string t = text;
    return v(t);
}

}  // namespace

TEST(CheckedOptions, IntegersAreDigitsOnlyAndNeverWrapOrSaturate) {
    const CLI::Validator seed = integerIn<uint64_t>(0, UINT64_MAX);
    EXPECT_EQ(check(seed, "18446744073709551615"), "");
    EXPECT_NE(check(seed, "18446744073709551616"), "");  // 2^64: beyond the type, not saturated
    EXPECT_NE(check(seed, "99999999999999999999"), "");
    EXPECT_NE(check(seed, "-1"), "");  // not wrapped to 2^64 - 1
    for (const char* bad : {"", " 5", "5 ", "+5", "0x10", "1e3", "1.0", "abc", "nan", "inf"})
        EXPECT_NE(check(seed, bad), "") << "'" << bad << "'";
    const CLI::Validator epochs = integerIn<int>(1, 1000000);
    EXPECT_EQ(check(epochs, "0"), "'0' is not an integer in [1, 1000000]");
    EXPECT_NE(check(epochs, "1000001"), "");
    EXPECT_NE(check(epochs, "4294967297"), "");  // beyond int: refused, not wrapped to 1
    std::string octal = "010";
    EXPECT_EQ(check(epochs, octal), "");
    EXPECT_EQ(octal, "10") << "rewritten in decimal: CLI11 would read a leading 0 as octal";
    const CLI::Validator spins = integerIn<long>(-1, 100);
    EXPECT_EQ(check(spins, "-1"), "");
    EXPECT_NE(check(spins, "-2"), "");
    EXPECT_NE(check(spins, "--1"), "");
}

TEST(CheckedOptions, RealsAreDecimalFiniteAndInRange) {
    const CLI::Validator tau = realIn<double>(0, 1, true, true);
    EXPECT_EQ(check(tau, "0.5"), "");
    EXPECT_EQ(check(tau, "5e-1"), "");
    EXPECT_EQ(check(tau, "0"), "'0' is not a number in (0, 1)");
    for (const char* bad :
         {"1", "", "nan", "NaN", "inf", "-inf", "1e400", "0x0.8p0", " 0.5", "0.5 ", "abc", "0.5x"})
        EXPECT_NE(check(tau, bad), "") << "'" << bad << "'";
    // A float option holds what it reads: 1e-50 is 0 as a float, outside (0, 10].
    const CLI::Validator lr = realIn<float>(0, 10, true, false);
    EXPECT_EQ(check(lr, "1e-3"), "");
    EXPECT_NE(check(lr, "1e-50"), "");
    EXPECT_NE(check(lr, "1e39"), "");
}

TEST(CheckedOptions, ChoicesAreCheckedAgainstTheirList) {
    const CLI::Validator encoder = oneOf(encoderChoices());
    EXPECT_EQ(check(encoder, "synth-dino"), "");
    EXPECT_EQ(check(encoder, "synth-clip"), "");
    EXPECT_EQ(check(encoder, "dino"), "");
    EXPECT_EQ(check(encoder, "dino=torchscript:/models/dino.pt"), "")
        << "ROLE=torchscript:PATH is valid";
    EXPECT_NE(check(encoder, "torchscript:/models/dino.pt"), "") << "a spec must say its role";
    EXPECT_NE(check(encoder, "dino=torchscript:"), "") << "the path may not be empty";
    EXPECT_NE(check(encoder, "torchscript"), "");
    EXPECT_NE(check(encoder, "synth-dino "), "");
    const std::string bogus = check(encoder, "bogus");
    EXPECT_NE(bogus.find("'bogus' is not one of dino, clip, synth-dino, synth-clip, "
                         "dino=synth-dino"),
              std::string::npos)
        << bogus;
}

TEST(CheckedOptions, DeclaringARangeBeyondTheTypeIsABug) {
    CLI::App app;
    unsigned count = 0;
    int small = 0;
    float f = 0;
    EXPECT_THROW(addInt(app, "--count", count, -1, 10, ""), std::logic_error);
    EXPECT_THROW(addInt(app, "--small", small, 0, 1ull << 40, ""), std::logic_error);
    EXPECT_THROW(addInt(app, "--empty", small, 5, 4, ""), std::logic_error);
    EXPECT_THROW(addReal(app, "--f", f, 0, 1e300, false, false, ""), std::logic_error);
    EXPECT_THROW(addReal(app, "--g", f, 0, INFINITY, false, false, ""), std::logic_error);
    CLI::Option* seed = addSeed(app, "--seed", count, "");
    ASSERT_NE(checkedOption(seed), nullptr);
    EXPECT_EQ(checkedOption(seed)->hiText, "4294967295");
}

// Issue 26, item 5: the failures as reported.

TEST(CheckedOptions, SixtyFourBitOptionsDoNotSaturate) {
    expectRefused(
        {"train", "--data", "d", "--out", "m.safetensors", "--max-steps", "99999999999999999999"},
        "--max-steps");
    expectRefused({"train", "--data", "d", "--out", "m.safetensors", "--val-every", "-1"},
                  "--val-every");
    expectRefused({"search", "--seed", "18446744073709551616"}, "--seed");
}

TEST(CheckedOptions, UnknownEncodersSplitsAndBackendsAreRefused) {
    expectRefused({"view", "--encoder", "bogus"}, "--encoder: 'bogus' is not one of");
    expectRefused({"figures", "--encoder", "bogus"}, "--encoder");
    expectRefused({"figures", "--split", "bogus"}, "--split: 'bogus' is not one of train, val");
    expectRefused({"generate", "--preset", "tiny", "--out", "w", "--backend", "bogus"},
                  "--backend");
    expectRefused({"generate", "--preset", "bogus", "--out", "w"}, "--preset");
    expectRefused({"search", "--agents", "bfs,bogus"}, "--agents: 'bogus'");
    expectRefused({"bench", "encode", "--encoder", "torchscript:m.pt"}, "--encoder");
}

TEST(CheckedOptions, BenchCountsRefuseMinusOneZeroAndEmpty) {
    for (const char* v : {"-1", "0", ""}) {
        expectRefused({"bench", "cluster", "--points", v}, "--points");
        expectRefused({"bench", "decision", "--steps", v}, "--steps");
        expectRefused({"bench", "train", "--batch", v}, "--batch");
        expectRefused({"bench", "query", "--dim", v}, "--dim");
        expectRefused({"bench", "npy-load", "--mib", v}, "--mib");
    }
    expectRefused({"bench", "cluster", "--threads", "-1"}, "--threads");
}

TEST(CheckedOptions, HugeBenchDecisionSizesAreRefusedAtOnce) {
    expectRefused({"bench", "decision", "--points", "99999999999999999999"}, "--points");
    expectRefused({"bench", "decision", "--observation", "99999999999999999999"}, "--observation");
    expectRefused({"bench", "decision", "--observation", "1000000000000"}, "--observation");
}

TEST(CheckedOptions, ScriptActionArgumentsAreRangeChecked) {
    const ActionRegistry& actions = studioActions();
    const auto refused = [&](const std::string& text, const std::string& needle) {
        const auto words = splitScriptLine(text);
        ASSERT_TRUE(words && !words->empty());
        ScriptLine line{1, words->front(), {words->begin() + 1, words->end()}};
        try {
            actions.check("s.txt", line);
            ADD_FAILURE() << text << " passed the check";
        } catch (const DataError& e) {
            EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
        }
    };
    refused("point-size -5", "s.txt:1: point-size: expected a number 1 to 32, got '-5'");
    refused("point-size 0x10", "point-size: '0x10' is not a number");
    refused("point-size inf", "point-size");
    refused("radius 1 -1", "radius:");
    refused("camera 0 0 0", "camera:");
    refused("camera 0 nan 3", "camera:");
    refused("frames -1", "frames:");
    refused("pick-point -3", "pick-point:");
    refused("pick 99999999 2", "pick:");
    refused("range percentile 5 500", "range:");
    refused("cut on -1", "cut:");
    refused("level -1", "level:");
    refused("floor 99999999999999999999", "floor:");
    refused("look 0 400", "look:");
    refused("look 1e6 0", "look:");
    refused("step 0", "step:");
    for (const char* ok :
         {"point-size 4", "radius 0.5 2", "camera 30 -20 8", "range 0 0.5", "range percentile 2 98",
          "range auto", "floor all", "cut off", "level 7", "frames 0", "look 9000 0"}) {
        const auto words = splitScriptLine(ok);
        ScriptLine line{1, words->front(), {words->begin() + 1, words->end()}};
        EXPECT_NO_THROW(actions.check("s.txt", line)) << ok;
    }
    // Through `proreff view --script`: refused before any GL or data loading, naming the action.
    const fs::path script =
        fs::temp_directory_path() / ("proreff_point_size_" + std::to_string(::getpid()) + ".txt");
    std::ofstream(script) << "ui off\npoint-size -5\n";
    expectRefused({"view", "--script", script.string(), "--screenshot", "shot.png"},
                  "point-size: expected a number 1 to 32, got '-5'");
    fs::remove(script);
}

TEST(CheckedOptions, ViewSizeIsCheckedWhileParsing) {
    expectRefused({"view", "--size", "10x10", "--screenshot", "s.png"}, "--size");
    expectRefused({"view", "--size", "99999999999x720", "--screenshot", "s.png"}, "--size");
}

TEST(CheckedOptions, HelpStillExitsZero) {
    const ForkResult r = forkCli({"search", "--help"});
    EXPECT_EQ(r.exitCode, 0) << r.err;
}
