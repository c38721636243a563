// The fuzzers' seed corpora (tests/fuzz/corpus) must stay valid inputs, or fuzzing starts from
// rejected files only.
#include <gtest/gtest.h>

#include <filesystem>

#include "core/errors.h"
#include "core/matterport/camera_conf.h"
#include "core/matterport/house_file.h"

using namespace proreff;

namespace {
// PROREFF_TEST_GOLDEN_DIR is tests/golden (which need not exist yet).
const std::filesystem::path kCorpus =
    std::filesystem::path(PROREFF_TEST_GOLDEN_DIR).parent_path() / "fuzz" / "corpus";
}  // namespace

TEST(MatterportSeedCorpus, HouseSeedsParse) {
    int parsed = 0;
    for (const auto& e : std::filesystem::directory_iterator(kCorpus / "house")) {
        if (e.path().filename() == "header_only.house") {
            EXPECT_THROW(readHouseFile(e.path()), DataError);  // the one rejected seed
            continue;
        }
        EXPECT_NO_THROW(readHouseFile(e.path())) << e.path();
        ++parsed;
    }
    EXPECT_GE(parsed, 4);
}

TEST(MatterportSeedCorpus, ConfSeedsParse) {
    int parsed = 0;
    for (const auto& e : std::filesystem::directory_iterator(kCorpus / "conf")) {
        EXPECT_NO_THROW(readCameraConf(e.path())) << e.path();
        ++parsed;
    }
    EXPECT_GE(parsed, 3);
    const CameraConf real = readCameraConf(kCorpus / "conf" / "real_like.conf");
    ASSERT_EQ(real.images.size(), 2u);
    EXPECT_EQ(real.images[1].yaw, 1);
    EXPECT_EQ(real.imagesOf("0e92a69a50414253a23043758f111cec").size(), 2u);
}
