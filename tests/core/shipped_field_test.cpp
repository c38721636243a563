// The shipped default fields (assets/fields/) still match the default world built by the current
// generator and the current stand-in encoder: if this fails, the generator or encoder changed
// since they were trained; retrain with scripts/train_default_field.sh.
#include <gtest/gtest.h>

#include "tests/common/scratch_dir.h"

#include <filesystem>
#include <string>
#include <utility>

#include "core/field/field_io.h"
#include "core/io/file_bytes.h"
#include "core/synthhouse/field_provenance.h"

using namespace proreff;
namespace fs = std::filesystem;

namespace {

class ShippedFieldTest : public test::ScratchDirTest {
  protected:
    /// A data folder claiming to be the default world (only its manifest is read).
    fs::path defaultWorld() { return world("default"); }
    fs::path world(const std::string& preset) {
        const fs::path d = dir_ / preset;
        fs::create_directories(d);
        writeFileAtomic(d / "synthhouse.json", R"({"preset":")" + preset + R"(","seed":1})");
        return d;
    }
};

TEST_F(ShippedFieldTest, DefaultFieldsMatchTheDefaultWorldAndEncoder) {
    const fs::path world = defaultWorld();
    const fs::path shipped = fs::path(PROREFF_ASSETS_DIR) / "fields/default.safetensors";
    ASSERT_TRUE(fs::exists(shipped)) << shipped;
    const LoadedField m = loadField(shipped, 768);
    EXPECT_EQ(m.info.encoder, "synth-dino");
    EXPECT_TRUE(m.align.has_value());
    EXPECT_EQ(fieldProvenanceMismatch(m.info, world), "")
        << "retrain: scripts/train_default_field.sh";
    const fs::path base = fs::path(PROREFF_ASSETS_DIR) / "fields/default_base.safetensors";
    ASSERT_TRUE(fs::exists(base)) << base;
    const LoadedField b = loadField(base, 768);
    EXPECT_EQ(b.info.encoder, "synth-dino");
    EXPECT_FALSE(b.align.has_value());
    EXPECT_EQ(fieldProvenanceMismatch(b.info, world), "")
        << "retrain: scripts/train_default_field.sh";
}

TEST_F(ShippedFieldTest, PaperFieldsMatchThePaperWorldAreSmallAndHoldNoMachinePath) {
    const fs::path world = this->world("paper");
    for (const auto& [name, aligned] : {std::pair{"paper", true}, std::pair{"paper_base", false}}) {
        const fs::path file =
            fs::path(PROREFF_ASSETS_DIR) / "fields" / (std::string(name) + ".safetensors");
        ASSERT_TRUE(fs::exists(file)) << file;
        EXPECT_LT(fs::file_size(file), 5u << 20) << file;
        const LoadedField m = loadField(file, 768);
        EXPECT_EQ(m.info.encoder, "synth-dino");
        EXPECT_EQ(m.align.has_value(), aligned) << file;
        EXPECT_EQ(m.info.training.points, 32) << file;  // the study's schedule
        EXPECT_EQ(fieldProvenanceMismatch(m.info, world), "")
            << "retrain: scripts/train_paper_fields.sh";
        EXPECT_EQ(m.info.training.data.find('/'), std::string::npos)
            << file << ": " << m.info.training.data;
        EXPECT_TRUE(fs::exists(fs::path(PROREFF_ASSETS_DIR) / "fields" /
                               (std::string(name) + ".log.jsonl")));
    }
}

}  // namespace
