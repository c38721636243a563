// Runs the built `proreff generate` and `proreff calibration` on a tiny SynthHouse world.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>

#include "core/features/language_prior.h"
#include "core/synthhouse/catalogue.h"

using namespace std::string_literals;
namespace fs = std::filesystem;

namespace {

struct Result {
    int exitCode;
    std::string out, err;
};

std::string slurp(const fs::path& file) {
    std::ifstream in(file);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

std::string quoted(const fs::path& p) {
    return "'" + p.string() + "'";
}

/// One tiny world for every test of the binary (generating it takes a few seconds).
class CalibrationTest : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        std::random_device rd;
        dir_ = new fs::path(fs::temp_directory_path() /
                            ("proreff_calibration_test_" + std::to_string(rd())));
        fs::create_directories(*dir_);
        const Result r =
            run("generate --preset tiny --out " + quoted(data()) + " --width 160 --height 128");
        ASSERT_EQ(r.exitCode, 0) << r.err;
    }
    static void TearDownTestSuite() {
        fs::remove_all(*dir_);
        delete dir_;
    }

    static fs::path data() { return *dir_ / "data"; }

    static Result run(const std::string& args) {
        const fs::path out = *dir_ / "stdout.txt", err = *dir_ / "stderr.txt";
        const std::string command =
            "'"s + PROREFF_BINARY + "' " + args + " > " + quoted(out) + " 2> " + quoted(err);
        const int status = std::system(command.c_str());
        return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
    }

    static fs::path* dir_;
};

fs::path* CalibrationTest::dir_ = nullptr;

const nlohmann::json& row(const nlohmann::json& rows, const std::string& key) {
    for (const auto& r : rows)
        if (r.at("row") == key) return r;
    throw std::runtime_error("no row " + key);
}

TEST_F(CalibrationTest, JsonHasEveryBandedRowInTableOrder) {
    const fs::path json = *dir_ / "calib.json", md = *dir_ / "calib.md";
    const Result r = run("calibration --data " + quoted(data()) + " --json " + quoted(json) +
                         " --markdown " + quoted(md) + " --max-images 200 --spins 6");
    ASSERT_EQ(r.exitCode, 0) << r.err << r.out;
    const auto j = nlohmann::json::parse(slurp(json));
    EXPECT_EQ(j.at("encoder"), "synth-dino");
    EXPECT_EQ(j.at("grid"), nlohmann::json({37, 37}));
    EXPECT_EQ(j.at("scans").size(), 3u);
    EXPECT_GT(j.at("targets").size(), 1u);
    EXPECT_LE(j.at("images_encoded").get<int>(), 200);
    EXPECT_GT(j.at("images_encoded").get<int>(), 0);
    EXPECT_LE(j.at("images_with_target").get<int>(), j.at("images_read").get<int>());
    EXPECT_EQ(j.at("per_target").size(), j.at("targets").size());

    const auto& rows = j.at("rows");
    ASSERT_EQ(rows.size(), 7u);
    for (const char* key :
         {"target_filling", "target_partly", "look_alike_filling", "same_room", "elsewhere"}) {
        const auto& b = row(rows, key);
        EXPECT_GT(b.at("count").get<int>(), 0) << key;
        EXPECT_TRUE(b.at("in_band").is_boolean()) << key;
        EXPECT_LE(b.at("p5").get<double>(), b.at("median").get<double>()) << key;
        EXPECT_LE(b.at("median").get<double>(), b.at("p95").get<double>()) << key;
        EXPECT_LE(b.at("mean_min").get<double>(), b.at("mean").get<double>()) << key;
        EXPECT_GE(b.at("mean_max").get<double>(), b.at("mean").get<double>()) << key;
    }
    const auto mean = [&](const char* key) { return row(rows, key).at("mean").get<double>(); };
    EXPECT_GT(mean("target_filling"), mean("target_partly"));
    EXPECT_GT(mean("target_partly"), mean("look_alike_filling"));
    EXPECT_GT(mean("target_partly"), mean("same_room"));
    EXPECT_GT(mean("look_alike_filling"), mean("elsewhere"));
    EXPECT_GT(mean("same_room"), mean("elsewhere"));

    // The printed table is the Markdown file, and names every row with its band.
    EXPECT_EQ(slurp(md), r.out.substr(0, slurp(md).size()));
    EXPECT_NE(r.out.find("| target filling the patch | > 0.55 |"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("| unrelated, elsewhere | < 0.15 |"), std::string::npos) << r.out;

    // The language prior's agreement with the generator, and the confusion table of 6 spins.
    const auto& a = j.at("prior_agreement");
    EXPECT_GT(a.at("correlation").get<double>(), 0.0);
    EXPECT_LT(a.at("correlation").get<double>(), 0.9);
    EXPECT_NE(r.out.find("Language prior vs the generator's placement rules"), std::string::npos);
    EXPECT_EQ(j.at("spins"), 6);
    EXPECT_NEAR(j.at("tau").get<double>(), 0.3, 1e-6);
    ASSERT_EQ(j.at("confusion").size(), j.at("targets").size());
    size_t stops = 0, above = 0;
    for (const auto& t : j.at("confusion")) {
        EXPECT_LE(t.at("spins").get<int>(), 6);
        EXPECT_LE(t.at("above_tau_not_target").get<int>(), t.at("above_tau").get<int>());
        EXPECT_LE(t.at("above_tau_stop").get<int>(), t.at("above_tau").get<int>());
        EXPECT_LE(t.at("false_stop_spins").get<int>(), t.at("stop_spins").get<int>());
        EXPECT_LE(t.at("stop_spins").get<int>(), t.at("spins").get<int>());
        stops += t.at("stop_spins").get<size_t>();
        above += t.at("above_tau").get<size_t>();
    }
    EXPECT_GT(above, 0u);
    EXPECT_GT(stops, 0u);
    EXPECT_NE(r.out.find("| **all targets** |"), std::string::npos) << r.out;
}

TEST_F(CalibrationTest, TheWorldsKnobsComeFromTheManifestAndMoveTheTable) {
    // A second world with every patch noisier and many distractors: more points above tau are off
    // their target. Same houses (same preset and seed), so the difference is the knobs'.
    const fs::path noisy = *dir_ / "noisy";
    const Result g = run("generate --preset tiny --out " + quoted(noisy) +
                         " --width 160 --height 128 --encoder-noise 2 --distractor-rate 0.05");
    ASSERT_EQ(g.exitCode, 0) << g.err;
    const auto manifest = nlohmann::json::parse(slurp(noisy / "synthhouse.json"));
    EXPECT_DOUBLE_EQ(manifest.at("encoder").at("noise_scale").get<double>(), 2.0);
    EXPECT_DOUBLE_EQ(manifest.at("encoder").at("distractor_rate").get<double>(), 0.05);
    EXPECT_DOUBLE_EQ(manifest.at("encoder").at("prior_strength").get<double>(), 1.0);
    const auto offShare = [&](const fs::path& world) {
        const fs::path json = *dir_ / "knobs.json";
        const Result r = run("calibration --data " + quoted(world) + " --json " + quoted(json) +
                             " --max-images 1 --spins 8 --targets 6");
        EXPECT_EQ(r.exitCode, 0) << r.err;
        const auto j = nlohmann::json::parse(slurp(json));
        size_t off = 0, above = 0;
        for (const auto& t : j.at("confusion")) {
            off += t.at("above_tau_not_target").get<size_t>();
            above += t.at("above_tau").get<size_t>();
        }
        return above ? double(off) / double(above) : 0.0;
    };
    EXPECT_GT(offShare(noisy), offShare(data()) + 0.05);  // measured: 0.39 against 0.29

    const Result bad = run("generate --preset tiny --no-images --out " + quoted(*dir_ / "bad") +
                           " --distractor-rate 1.5");
    EXPECT_EQ(bad.exitCode, 1);
    EXPECT_NE(bad.err.find("--distractor-rate"), std::string::npos) << bad.err;
    EXPECT_FALSE(fs::exists(*dir_ / "bad" / "synthhouse.json"));
}

TEST_F(CalibrationTest, TargetAndScanLimits) {
    const fs::path json = *dir_ / "limited.json";
    const std::string scan =
        slurp(data() / "scans.txt").substr(0, slurp(data() / "scans.txt").find('\n'));
    const Result r =
        run("calibration --data " + quoted(data()) + " --json " + quoted(json) +
            " --targets 2 --max-images 20 --scans " + scan + " --encoder synth-clip --rooms prior");
    ASSERT_EQ(r.exitCode, 0) << r.err << r.out;
    const auto j = nlohmann::json::parse(slurp(json));
    EXPECT_EQ(j.at("encoder"), "synth-clip");
    EXPECT_EQ(j.at("scans"), nlohmann::json::array({scan}));
    EXPECT_EQ(j.at("targets").size(), 2u);
    EXPECT_LE(j.at("images_encoded").get<int>(), 20);
    EXPECT_EQ(j.at("rooms"), "prior");
    for (const auto& t : j.at("per_target")) {
        std::vector<std::string> expected;
        for (const auto& [category, rooms] : proreff::languagePrior())
            if (category == t.at("target"))
                for (const auto& [room, weight] : rooms)
                    if (weight > 0) expected.push_back(room);
        EXPECT_FALSE(expected.empty()) << t.at("target");
        EXPECT_EQ(t.at("target_rooms").get<std::vector<std::string>>(), expected);
    }

    const Result bad = run("calibration --data " + quoted(data()) + " --scans nosuchscan");
    EXPECT_EQ(bad.exitCode, 1);
    EXPECT_NE(bad.err.find("nosuchscan"), std::string::npos) << bad.err;
}

TEST_F(CalibrationTest, MissingInstanceImageIsADataErrorNamingTheFile) {
    const fs::path copy = *dir_ / "broken";
    fs::copy(data(), copy, fs::copy_options::recursive);
    fs::path removed;
    for (const auto& e : fs::recursive_directory_iterator(copy))
        if (e.path().parent_path().filename() == "synth_instance_images") {
            removed = e.path();
            break;
        }
    ASSERT_FALSE(removed.empty());
    fs::remove(removed);
    const Result r = run("calibration --data " + quoted(copy));
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find(removed.filename().string()), std::string::npos) << r.err;

    fs::remove_all(removed.parent_path());
    const Result none = run("calibration --data " + quoted(copy));
    EXPECT_EQ(none.exitCode, 1);
    EXPECT_NE(none.err.find("synth_instance_images"), std::string::npos) << none.err;
}

}  // namespace
