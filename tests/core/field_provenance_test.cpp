// Fields are tied to the world and encoder they were trained on.
#include <gtest/gtest.h>

#include "tests/common/scratch_dir.h"

#include <filesystem>

#include "core/errors.h"
#include "core/field/field_io.h"
#include "core/io/file_bytes.h"
#include "core/synthhouse/field_provenance.h"
#include "core/synthhouse/synth_encoders.h"
#include "core/synthhouse/world_fingerprint.h"
#include "core/synthhouse/world_manifest.h"

using namespace proreff;
namespace fs = std::filesystem;

namespace {

class FieldProvenanceTest : public test::ScratchDirTest {
  protected:
    fs::path world(const std::string& name, const std::string& preset, int seed) {
        const fs::path d = dir_ / name;
        fs::create_directories(d);
        writeFileAtomic(d / "synthhouse.json",
                        "{\"preset\":\"" + preset + "\",\"seed\":" + std::to_string(seed) + "}");
        return d;
    }
};

TEST_F(FieldProvenanceTest, FingerprintsAreStableAndSeparateWorldsAndEncoders) {
    EXPECT_EQ(worldFingerprint("tiny", 3), worldFingerprint("tiny", 3));
    EXPECT_NE(worldFingerprint("tiny", 3), worldFingerprint("tiny", 4));
    EXPECT_EQ(worldFingerprint("tiny", 3).size(), 16u);
    EXPECT_EQ(encoderFingerprint("synth-dino"), encoderFingerprint("synth-dino"));
    EXPECT_NE(encoderFingerprint("synth-dino"), encoderFingerprint("synth-clip"));
    EXPECT_THROW(worldFingerprint("no-such-preset", 1), std::exception);
}

TEST_F(FieldProvenanceTest, StampedFieldFitsItsWorldOnly) {
    FieldFileInfo info;
    info.encoder = "synth-dino";
    stampFieldProvenance(info, world("a", "tiny", 3));
    EXPECT_EQ(info.world, "synthhouse:tiny:3");
    EXPECT_EQ(info.worldFingerprint, worldFingerprint("tiny", 3));
    EXPECT_EQ(info.encoderFingerprint, encoderFingerprint("synth-dino"));
    EXPECT_EQ(fieldProvenanceMismatch(info, dir_ / "a"), "");
    EXPECT_NE(fieldProvenanceMismatch(info, world("b", "tiny", 4)).find("synthhouse:tiny:4"),
              std::string::npos);
    FieldFileInfo stale = info;
    stale.worldFingerprint = "0000000000000000";
    EXPECT_NE(fieldProvenanceMismatch(stale, dir_ / "a").find("differently"), std::string::npos);
    FieldFileInfo otherEncoder = info;
    otherEncoder.encoderFingerprint = encoderFingerprint("synth-clip");
    EXPECT_NE(fieldProvenanceMismatch(otherEncoder, dir_ / "a"), "");
    // Real data (no manifest): nothing to check, nothing stamped.
    fs::create_directories(dir_ / "real");
    EXPECT_EQ(fieldProvenanceMismatch(FieldFileInfo{}, dir_ / "real"), "");
    stampFieldProvenance(info, dir_ / "real");
    EXPECT_TRUE(info.world.empty());
}

TEST_F(FieldProvenanceTest, MalformedManifestIsNamed) {
    fs::create_directories(dir_ / "bad");
    writeFileAtomic(dir_ / "bad" / "synthhouse.json", "{\"preset\": 3");
    FieldFileInfo info;
    try {
        stampFieldProvenance(info, dir_ / "bad");
        FAIL() << "no error";
    } catch (const std::exception& e) {
        EXPECT_NE(std::string(e.what()).find("synthhouse.json"), std::string::npos) << e.what();
    }
}

}  // namespace

namespace {

TEST(WorldManifest, EncoderKnobsReadWithDefaultsAndValidated) {
    const auto dir = fs::temp_directory_path() / "proreff_manifest_knobs_test";
    fs::create_directories(dir);
    writeFileAtomic(dir / "synthhouse.json", R"({"preset":"tiny","seed":2})");
    auto m = readWorldManifest(dir);
    ASSERT_TRUE(m.has_value());
    EXPECT_EQ(m->encoder, SynthEncoderKnobs{});
    writeFileAtomic(dir / "synthhouse.json", R"({"preset":"tiny","seed":2,"encoder":)" +
                                                 encoderKnobsJson({2.f, 0.5f, 0.01f}) + "}");
    m = readWorldManifest(dir);
    EXPECT_EQ(m->encoder, (SynthEncoderKnobs{2.f, 0.5f, 0.01f}));
    EXPECT_EQ(worldEncoderKnobs(dir), (SynthEncoderKnobs{2.f, 0.5f, 0.01f}));
    // A field stamped on this world does not fit the same houses with the default knobs.
    FieldFileInfo info;
    info.encoder = "synth-dino";
    stampFieldProvenance(info, dir);
    EXPECT_EQ(fieldProvenanceMismatch(info, dir), "");
    writeFileAtomic(dir / "synthhouse.json", R"({"preset":"tiny","seed":2})");
    EXPECT_NE(fieldProvenanceMismatch(info, dir).find("knobs"), std::string::npos);

    writeFileAtomic(dir / "synthhouse.json",
                    R"({"preset":"tiny","seed":2,"encoder":{"distractor_rate":-1}})");
    try {
        readWorldManifest(dir);
        FAIL() << "accepted a negative distractor rate";
    } catch (const DataError& e) {
        EXPECT_NE(std::string(e.what()).find("synthhouse.json"), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("distractor rate"), std::string::npos);
    }
    fs::remove_all(dir);
}

}  // namespace
