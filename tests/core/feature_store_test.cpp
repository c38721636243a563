#include <gtest/gtest.h>

#include "tests/common/scratch_dir.h"

#include <filesystem>
#include <random>

#include "core/errors.h"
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
