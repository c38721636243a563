// The whole pipeline on data with no SynthHouse in it (issue 22, item 5): a tiny generated world
// stripped to the Matterport3D layout (no synthhouse.json, no instance images), two small
// TorchScript image encoders made here for the dino and clip roles, their text tables, then
// every verb a researcher with the real dataset runs, checking what each one produced.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <random>
#include <set>

#include "core/features/feature_store.h"
#include "core/features/text_table.h"
#include "core/matterport/house_file.h"
#include "core/search/agent_factory.h"
#include "core/search/benchmark_table.h"
#include "core/search/challenge_io.h"
#include "core/search/episode_io.h"
#include "core/world/data_folder.h"
#include "patch_embed_module.h"
#include "run_cli.h"

namespace proreff::test {
namespace {

namespace fs = std::filesystem;

/// Every category name of every .house of `data` (raw and mpcat40), sorted and distinct.
std::vector<std::string> houseNames(const fs::path& data) {
    std::set<std::string> names;
    for (const std::string& scan : openDataFolder(data).scans) {
        const House h = readHouseFile(data / scan / "house_segmentations" / (scan + ".house"));
        for (const HouseCategory& c : h.categories) {
            if (!c.name.empty()) names.insert(c.name);
            if (!c.mpcat40Name.empty()) names.insert(c.mpcat40Name);
        }
    }
    return {names.begin(), names.end()};
}

/// A table of unit vectors of width `dim` for `names` (seeded), written to `file`.
void writeTable(const fs::path& file, const std::vector<std::string>& names, int dim,
                uint32_t seed) {
    TextTable t;
    t.encoder = "a test text tower";
    t.names = names;
    t.embeddings.resize(Eigen::Index(names.size()), dim);
    std::mt19937 rng(seed);
    std::normal_distribution<float> normal;
    for (Eigen::Index r = 0; r < t.embeddings.rows(); ++r) {
        for (int c = 0; c < dim; ++c) t.embeddings(r, c) = normal(rng);
        t.embeddings.row(r).normalize();
    }
    writeTextTable(file, t);
}

int changedPixels(const fs::path& a, const fs::path& b) {
    const cv::Mat x = cv::imread(a.string()), y = cv::imread(b.string());
    if (x.empty() || y.empty() || x.size() != y.size()) return -1;
    cv::Mat diff;
    cv::absdiff(x, y, diff);
    return cv::countNonZero(diff.reshape(1) > 10);
}

TEST(MatterportPipeline, EveryVerbRunsOnDataWithNoSynthHouseInIt) {
    TempDir dir("matterport");
    const fs::path data = dir.path / "data";
    CliResult r = runCli(
        "generate --preset tiny --seed 5 --width 160 --height 128 --out " + quoted(data), dir.path);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    // Strip what only SynthHouse writes.
    fs::remove(data / "synthhouse.json");
    for (const std::string& scan : openDataFolder(data).scans) {
        ASSERT_TRUE(fs::exists(data / scan / "synth_instance_images"));
        fs::remove_all(data / scan / "synth_instance_images");
    }
    r = runCli("info " + quoted(data), dir.path);
    ASSERT_EQ(r.exitCode, 0) << r.err;

    // The stand-ins cannot read real data: the message says what to pass instead.
    r = runCli("extract --data " + quoted(data), dir.path);
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("dino=torchscript:"), std::string::npos) << r.err;
    // A TorchScript spec must say its role.
    const fs::path dino =
        saveModule(dir.path / "dino.pt", makePatchEmbed(14, 3, 11, 24), 14, kTokens);
    const fs::path clip = saveModule(
        dir.path / "clip.pt", makePatchEmbed(16, 3, 12, 12), 16,
        "    t = y.flatten(2).transpose(1, 2)\n    return torch.cat([t.mean(1, True), t], 1)\n");
    r = runCli("extract --data " + quoted(data) + " --encoder torchscript:" + dino.string(),
               dir.path);
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("dino=torchscript:PATH"), std::string::npos) << r.err;

    // Both roles from the modules, at an 8 x 8 grid (inputs 112 and 128 px).
    const std::string extract =
        "extract --data " + quoted(data) +
        " --grid 8 --encoder dino=" + quoted(fs::path("torchscript:" + dino.string())) +
        " --encoder clip=" + quoted(fs::path("torchscript:" + clip.string()));
    r = runCli(extract, dir.path);
    ASSERT_EQ(r.exitCode, 0) << r.err << r.out;
    const std::string scan = openDataFolder(data).scans.front();
    const FeatureMeta dm = readFeatureMeta(data / scan / "features" / "dino" / "meta.json");
    const FeatureMeta cm = readFeatureMeta(data / scan / "features" / "clip" / "meta.json");
    EXPECT_EQ(dm.role, "dino");
    EXPECT_EQ(dm.encoder, "torchscript:" + dino.string());
    EXPECT_EQ(dm.dim, 24);
    EXPECT_EQ(dm.gridRows, 8);
    EXPECT_NE(dm.encoderFingerprint.find("8x8 patch 14"), std::string::npos)
        << dm.encoderFingerprint;
    EXPECT_EQ(cm.role, "clip");
    EXPECT_EQ(cm.dim, 12);
    EXPECT_NE(cm.encoderFingerprint.find("8x8 patch 16"), std::string::npos);
    EXPECT_NE(dm.encoderFingerprint, cm.encoderFingerprint);
    // The fingerprint makes a TorchScript cloud up to date: extracting again does nothing.
    r = runCli(extract, dir.path);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("dino (torchscript:" + dino.string() + "): all"), std::string::npos)
        << r.out;

    // No text side yet: a query names the table to import.
    r = runCli("export-cloud --data " + quoted(data) + " --no-color --query chair --out " +
                   quoted(dir.path / "q.ply"),
               dir.path);
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("text-table import"), std::string::npos) << r.err;

    const std::vector<std::string> names = houseNames(data);
    ASSERT_GE(names.size(), 4u);
    for (const auto& [role, width] : {std::pair<std::string, int>{"dino", 24}, {"clip", 12}}) {
        const fs::path file = dir.path / (role + "_table.safetensors");
        writeTable(file, names, width, uint32_t(width));
        r = runCli(
            "text-table import " + quoted(file) + " --data " + quoted(data) + " --role " + role,
            dir.path);
        ASSERT_EQ(r.exitCode, 0) << r.err;
        ASSERT_TRUE(fs::exists(data / "text" / (role + ".safetensors")));
    }
    // A table of another width than the role's clouds is refused, naming the file.
    writeTable(dir.path / "narrow.safetensors", names, 5, 9);
    r = runCli("text-table import " + quoted(dir.path / "narrow.safetensors") + " --data " +
                   quoted(data) + " --role dino",
               dir.path);
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("narrow.safetensors"), std::string::npos) << r.err;

    // Train a few hundred steps on the dino role's clouds.
    const fs::path field = dir.path / "field.safetensors";
    r = runCli("train --data " + quoted(data) + " --out " + quoted(field) +
                   " --epochs 1 --max-steps 200 --points 64 --val-every 100",
               dir.path);
    ASSERT_EQ(r.exitCode, 0) << r.err << r.out;
    const LoadedField trained = loadField(field);
    EXPECT_EQ(trained.info.embeddingDim, 24);
    EXPECT_EQ(trained.info.encoder, "torchscript:" + dino.string());
    EXPECT_EQ(trained.info.encoderRole, "dino");
    EXPECT_EQ(trained.info.encoderFingerprint, dm.encoderFingerprint);
    EXPECT_TRUE(trained.info.world.empty()) << "real data has no SynthHouse world";

    r = runCli("eval-field --data " + quoted(data) + " --model " + quoted(field) + " --out " +
                   quoted(dir.path / "eval.json") + " --points 200 --viewpoints 4",
               dir.path);
    ASSERT_EQ(r.exitCode, 0) << r.err << r.out;
    const auto eval = nlohmann::json::parse(slurpFile(dir.path / "eval.json"));
    EXPECT_FALSE(eval.empty());

    // A data-wide target list (mpcat40 names), then challenges with goals from the .house boxes
    // (no instance images to derive them from): every target is listed.
    std::vector<std::string> listed;
    for (const char* n : {"chair", "table", "sofa", "bed", "toilet", "sink", "cabinet", "plant"})
        if (std::binary_search(names.begin(), names.end(), std::string(n))) listed.push_back(n);
    ASSERT_GE(listed.size(), 3u);
    {
        std::string text = "# the targets of this data\n";
        for (const std::string& n : listed) text += n + "\n";
        std::ofstream(data / "targets.txt") << text;
    }
    const fs::path challenges = dir.path / "c.json";
    r = runCli("challenges --data " + quoted(data) + " --split test --seed 2 --per-building 3 " +
                   "--goals boxes --out " + quoted(challenges),
               dir.path);
    ASSERT_EQ(r.exitCode, 0) << r.err << r.out;
    const ChallengeSet set = readChallenges(challenges);
    ASSERT_FALSE(set.challenges.empty());
    for (const Challenge& c : set.challenges) {
        EXPECT_FALSE(c.goals.empty()) << c.id;
        EXPECT_NE(std::find(listed.begin(), listed.end(), c.target), listed.end()) << c.target;
    }

    const fs::path ceiling = dir.path / "ceiling.safetensors";
    r = runCli("ceiling --data " + quoted(data) + " --split train --out " + quoted(ceiling),
               dir.path);
    ASSERT_EQ(r.exitCode, 0) << r.err << r.out;

    const std::vector<std::string> agents = knownAgentNames();  // all, controls and ceilings
    std::string list;
    for (const std::string& a : agents) list += (list.empty() ? "" : ",") + a;
    const fs::path runs = dir.path / "runs";
    r = runCli("search --data " + quoted(data) + " --challenges " + quoted(challenges) +
                   " --agents " + list + " --model " + quoted(field) + " --empirical " +
                   quoted(ceiling) + " --seed 1 --out " + quoted(runs),
               dir.path);
    ASSERT_EQ(r.exitCode, 0) << r.err << r.out;
    const EpisodeFile episodes = readEpisodeFile(runs / "episodes.jsonl");
    ASSERT_EQ(episodes.episodes.size(), agents.size() * set.challenges.size());
    std::set<std::string> seen;
    for (const Episode& e : episodes.episodes) {
        seen.insert(e.agent);
        EXPECT_FALSE(e.path.empty()) << e.agent << " " << e.challenge;
        EXPECT_GT(e.shortest, 0.0) << e.challenge;
        const double spl = e.success ? e.shortest / std::max(e.pathLength, e.shortest) : 0.0;
        EXPECT_NEAR(e.spl, spl, 1e-9) << e.agent << " " << e.challenge;
    }
    EXPECT_EQ(seen.size(), agents.size());
    // run.json records what filled each role.
    const auto fingerprints =
        nlohmann::json::parse(slurpFile(runs / "run.json")).at("data_fingerprints");
    EXPECT_EQ(fingerprints.at("encoders").at("dino").at("fingerprint"), dm.encoderFingerprint);
    EXPECT_EQ(fingerprints.at("encoders").at("clip").at("dim"), 12);
    EXPECT_TRUE(fingerprints.at("clouds").contains(set.challenges.front().scan + "/dino"));

    r = runCli("report " + quoted(runs) + " --data " + quoted(data) + " --out " +
                   quoted(dir.path / "report"),
               dir.path);
    ASSERT_EQ(r.exitCode, 0) << r.err << r.out;
    EXPECT_NE(r.out.find("0 of " + std::to_string(episodes.episodes.size()) + " episodes disagree"),
              std::string::npos)
        << r.out;
    const std::string table = slurpFile(dir.path / "report" / "table.md");
    for (const std::string& a : agents)
        EXPECT_NE(table.find(agentLabel(a)), std::string::npos) << a << "\n" << table;

    const std::string target = set.challenges.front().target;
    r = runCli("export-cloud --data " + quoted(data) + " --scan " + set.challenges.front().scan +
                   " --no-color --query " + quoted(fs::path(target)) + " --model " + quoted(field) +
                   " --out " + quoted(dir.path / "cloud.ply"),
               dir.path);
    ASSERT_EQ(r.exitCode, 0) << r.err << r.out;
    EXPECT_GT(fs::file_size(dir.path / "cloud.ply"), 1000u);
    r = runCli("export-cloud --data " + quoted(data) + " --no-color --query zorblax --out " +
                   quoted(dir.path / "bad.ply"),
               dir.path);
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("unknown word 'zorblax'"), std::string::npos) << r.err;

    // The studio: a query from the table colours the cloud, another query other pixels, the
    // cells colouring scores the field's cells, and the search's episodes replay.
    const std::string other = *std::find_if(names.begin(), names.end(),
                                            [&](const std::string& n) { return n != target; });
    const fs::path a = dir.path / "a.png", b = dir.path / "b.png", cells = dir.path / "cells.png";
    std::ofstream(dir.path / "s.txt")
        << "ui off\npoint-size 4\nquery " << target << "\nscreenshot " << a.string() << "\nquery "
        << other << "\nscreenshot " << b.string() << "\ncolor cells\nscreenshot " << cells.string()
        << "\n";
    r = runCli("view --data " + quoted(data) + " --scan " + set.challenges.front().scan +
                   " --size 320x240 --model " + quoted(field) + " --script " +
                   quoted(dir.path / "s.txt"),
               dir.path);
    ASSERT_EQ(r.exitCode, 0) << r.err << r.out;
    EXPECT_GT(changedPixels(a, b), 100) << "another query should colour other pixels";
    EXPECT_NE(r.out.find("cells for \"" + other + "\""), std::string::npos) << r.out;
    const fs::path replay = dir.path / "replay.png";
    std::ofstream(dir.path / "r.txt") << "step 2\nscreenshot " << replay.string() << "\n";
    r = runCli("view --data " + quoted(data) + " --size 320x240 --runs " + quoted(runs) +
                   " --script " + quoted(dir.path / "r.txt"),
               dir.path);
    ASSERT_EQ(r.exitCode, 0) << r.err << r.out;
    EXPECT_TRUE(fs::exists(replay));
}

}  // namespace
}  // namespace proreff::test
