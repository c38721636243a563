#include <gtest/gtest.h>

#include "tests/common/scratch_dir.h"

#include <cmath>
#include <filesystem>
#include <limits>
#include <random>

#include "core/errors.h"
#include "core/features/encoder_role.h"
#include "core/features/feature_store.h"
#include "core/io/npy.h"

using namespace proreff;
namespace fs = std::filesystem;

namespace {

class FeatureStoreTest : public test::ScratchDirTest {
  protected:
    FeatureCloud cloud(int dim, size_t n, int viewpoint) const {
        FeatureCloud c;
        c.dim = dim;
        std::vector<float> e(static_cast<size_t>(dim));
        for (size_t i = 0; i < n; ++i) {
            std::fill(e.begin(), e.end(), 0.f);
            e[i % size_t(dim)] = 1.f;
            c.append(Eigen::Vector3f(float(i), 2.f, 3.f), e.data(), viewpoint, uint8_t(i % 18));
        }
        return c;
    }

    void write(int dim, size_t chunks) {
        FeatureMeta meta{"test-enc", dim, 4, 4, {"vpA", "vpB"}, 0};
        FeatureCloudWriter w(dir_ / "cloud", meta);
        for (size_t k = 0; k < chunks; ++k) w.append(cloud(dim, 10, int(k % 2)));
        w.finish();
    }
};

}  // namespace

TEST_F(FeatureStoreTest, StreamedChunksReadBackMapped) {
    write(8, 3);
    const StoredFeatureCloud s(dir_ / "cloud");
    ASSERT_EQ(s.size(), 30u);
    EXPECT_EQ(s.dim(), 8);
    EXPECT_EQ(s.meta().encoder, "test-enc");
    EXPECT_EQ(s.meta().viewpoints, (std::vector<std::string>{"vpA", "vpB"}));
    EXPECT_FLOAT_EQ(s.positions()[3 * 12], 2.f);  // point 2 of chunk 1
    EXPECT_EQ(s.viewpoints()[12], 1);
    EXPECT_EQ(s.cameras()[12], 2);
    std::vector<float> e(8);
    s.embedding(13, e.data());
    EXPECT_FLOAT_EQ(e[3], 1.f);
    EXPECT_FLOAT_EQ(e[2], 0.f);
}

TEST_F(FeatureStoreTest, UnfinishedWriteKeepsThePreviousCloud) {
    write(8, 1);
    {
        FeatureMeta meta{"test-enc", 8, 4, 4, {"vpA"}, 0};
        FeatureCloudWriter w(dir_ / "cloud", meta);
        w.append(cloud(8, 50, 0));
    }  // destroyed without finish()
    EXPECT_FALSE(fs::exists(dir_ / "cloud.partial"));
    EXPECT_EQ(StoredFeatureCloud(dir_ / "cloud").size(), 10u);
}

TEST_F(FeatureStoreTest, ASwapCutBetweenItsRenamesIsRecovered) {
    write(8, 1);
    // What finish() leaves when killed after moving the old cloud aside: no cloud, ".old".
    fs::rename(dir_ / "cloud", dir_ / "cloud.old");
    EXPECT_TRUE(recoverCutSwap(dir_ / "cloud"));
    EXPECT_FALSE(recoverCutSwap(dir_ / "cloud"));  // nothing left to do
    fs::rename(dir_ / "cloud", dir_ / "cloud.old");
    EXPECT_EQ(StoredFeatureCloud(dir_ / "cloud").size(), 10u);  // a reader reads it in place
    EXPECT_FALSE(fs::exists(dir_ / "cloud"));
    write(8, 2);  // and so does the next extraction, which then replaces it
    EXPECT_EQ(StoredFeatureCloud(dir_ / "cloud").size(), 20u);
    EXPECT_FALSE(fs::exists(dir_ / "cloud.old"));
}

TEST_F(FeatureStoreTest, WrongWidthChunkIsRejected) {
    FeatureMeta meta{"test-enc", 8, 4, 4, {"vpA"}, 0};
    FeatureCloudWriter w(dir_ / "cloud", meta);
    EXPECT_THROW(w.append(cloud(16, 5, 0)), DataError);
}

TEST_F(FeatureStoreTest, BadStoredFilesAreNamed) {
    EXPECT_THROW(StoredFeatureCloud(dir_ / "nothing"), DataError);
    write(8, 2);
    const fs::path emb = dir_ / "cloud" / "embeddings.npy";
    // Wrong width: an embeddings array of 4 columns where meta.json says 8.
    const std::vector<uint16_t> narrow(20 * 4, 0);
    writeNpy(emb, DType::F16, {20, 4}, narrow.data());
    try {
        StoredFeatureCloud s(dir_ / "cloud");
        FAIL() << "no error";
    } catch (const DataError& e) {
        EXPECT_NE(std::string(e.what()).find("embeddings.npy"), std::string::npos) << e.what();
    }
    // Truncated file.
    write(8, 2);
    fs::resize_file(emb, fs::file_size(emb) - 7);
    EXPECT_THROW(StoredFeatureCloud(dir_ / "cloud"), DataError);
    // A viewpoint index outside meta.json's list.
    write(8, 2);
    const std::vector<int32_t> vp(20, 5);
    writeNpy(dir_ / "cloud" / "viewpoint.npy", DType::I32, {20}, vp.data());
    EXPECT_THROW(StoredFeatureCloud(dir_ / "cloud"), DataError);
}

/// Each bad content is refused on open with its file and its first bad row (issue 26, finding 5).
TEST_F(FeatureStoreTest, BadContentsAreRefusedWithTheFileAndRow) {
    const auto problem = [&]() -> std::string {
        try {
            StoredFeatureCloud s(dir_ / "cloud");
        } catch (const DataError& e) {
            return e.what();
        }
        return {};
    };
    const fs::path dir = dir_ / "cloud";
    write(8, 2);
    ASSERT_EQ(problem(), "");
    const NpyArray pos = readNpy(dir / "positions.npy");
    std::vector<float> p(pos.values<float>().begin(), pos.values<float>().end());
    p[3 * 7 + 1] = std::nanf("");
    writeNpy(dir / "positions.npy", {20, 3}, std::span<const float>(p));
    EXPECT_NE(problem().find("positions.npy: row 7: position"), std::string::npos) << problem();
    p[3 * 7 + 1] = std::numeric_limits<float>::infinity();
    writeNpy(dir / "positions.npy", {20, 3}, std::span<const float>(p));
    EXPECT_NE(problem().find("row 7"), std::string::npos) << problem();

    write(8, 2);
    std::vector<uint16_t> e(20 * 8, 0x3C00);                            // 1.0
    std::fill(e.begin() + 3 * 8, e.begin() + 4 * 8, uint16_t(0x8000));  // -0.0: all zeros
    writeNpy(dir / "embeddings.npy", DType::F16, {20, 8}, e.data());
    EXPECT_NE(problem().find("embeddings.npy: row 3: the embedding is all zeros"),
              std::string::npos)
        << problem();
    std::fill(e.begin() + 3 * 8, e.begin() + 4 * 8, uint16_t(0x3C00));
    e[11 * 8 + 5] = 0x7E00;  // NaN
    writeNpy(dir / "embeddings.npy", DType::F16, {20, 8}, e.data());
    EXPECT_NE(problem().find("embeddings.npy: row 11: the embedding holds NaN"), std::string::npos)
        << problem();
    e[11 * 8 + 5] = 0x7C00;  // +inf
    writeNpy(dir / "embeddings.npy", DType::F16, {20, 8}, e.data());
    EXPECT_NE(problem().find("row 11"), std::string::npos) << problem();

    write(8, 2);
    std::vector<uint8_t> cam(20, 0);
    cam[19] = 200;  // the rig has 18 images
    writeNpy(dir / "camera.npy", DType::U8, {20}, cam.data());
    EXPECT_NE(problem().find("camera.npy: row 19: camera 200 outside the rig's 18 images"),
              std::string::npos)
        << problem();
    write(8, 2);
    std::vector<int32_t> vp(20, 0);
    vp[4] = -1;
    writeNpy(dir / "viewpoint.npy", DType::I32, {20}, vp.data());
    EXPECT_NE(problem().find("viewpoint.npy: row 4: viewpoint index -1"), std::string::npos)
        << problem();
}

// Clouds are stored by role; a folder from before roles (features/synth-dino) still reads until
// the role's own folder exists, and new clouds are never written into it.
TEST(FeatureStore, RolesNameTheFolderAndOldStandInFoldersStillRead) {
    const fs::path root = fs::temp_directory_path() / "proreff_feature_roles";
    fs::remove_all(root);
    EXPECT_EQ(featureDir(root, "s", "dino"), root / "s" / "features" / "dino");
    EXPECT_EQ(featureDir(root, "s", "synth-clip"), root / "s" / "features" / "clip");
    EXPECT_THROW(featureDir(root, "s", "torchscript:/m.pt"), UsageError);
    EXPECT_THROW(roleFeatureDir(root, "s", "dinov3"), UsageError);

    const fs::path legacy = root / "s" / "features" / "synth-dino";
    {
        FeatureCloudWriter w(legacy, FeatureMeta{"synth-dino", 4, 1, 1, {"v"}, 0});
        w.finish();
    }
    EXPECT_EQ(featureDir(root, "s", "dino"), legacy);
    EXPECT_EQ(roleFeatureDir(root, "s", "dino"), root / "s" / "features" / "dino");
    const StoredFeatureCloud old(featureDir(root, "s", "dino"));
    EXPECT_EQ(old.meta().role, "dino") << "the writer fills the role from the stand-in's name";
    {
        FeatureMeta m{"torchscript:/m.pt", 4, 2, 2, {"v"}, 0};
        m.role = "dino";
        m.encoderFingerprint = "torchscript 0123 2x2 patch 14";
        FeatureCloudWriter w(roleFeatureDir(root, "s", "dino"), m);
        w.finish();
    }
    EXPECT_EQ(featureDir(root, "s", "dino"), root / "s" / "features" / "dino");
    const FeatureMeta read = readFeatureMeta(featureDir(root, "s", "dino") / "meta.json");
    EXPECT_EQ(read.role, "dino");
    EXPECT_EQ(read.encoder, "torchscript:/m.pt");
    EXPECT_EQ(read.encoderFingerprint, "torchscript 0123 2x2 patch 14");
    fs::remove_all(root);
}

TEST(EncoderRole, ChoicesNameARoleAndAnEncoder) {
    EXPECT_EQ(parseEncoderChoice("synth-dino").role, "dino");
    EXPECT_EQ(parseEncoderChoice("clip").spec, "synth-clip");
    const EncoderChoice t = parseEncoderChoice("dino=torchscript:/x/dinov2.pt");
    EXPECT_EQ(t.role, "dino");
    EXPECT_EQ(t.spec, "torchscript:/x/dinov2.pt");
    EXPECT_EQ(parseEncoderChoice("clip=synth-clip").spec, "synth-clip");
    EXPECT_THROW(parseEncoderChoice("torchscript:/x.pt"), UsageError);  // which role?
    EXPECT_THROW(parseEncoderChoice("siglip=torchscript:/x.pt"), UsageError);
    EXPECT_THROW(parseEncoderChoice("dino="), UsageError);
    EXPECT_THROW(parseEncoderChoice("clip=synth-dino"), UsageError);
    EXPECT_EQ(roleOf("synth-clip"), "clip");
    EXPECT_EQ(roleOf("torchscript:/x.pt"), "");
    EXPECT_EQ(standInEncoder("dino"), "synth-dino");
}
