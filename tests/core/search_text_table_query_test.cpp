// The search's text queries come from the role's text table when the data folder has one
// (DATA/text/<role>.safetensors): its rows, an unknown word named with the nearest names, a table
// of the wrong width refused naming the file; without a table, the encoder's own text side.
#include <gtest/gtest.h>

#include "core/errors.h"
#include "core/features/text_table.h"
#include "core/search/search_world.h"
#include "core/synthhouse/synth_encoders.h"
#include "search_test_world.h"

using namespace proreff;
using namespace proreff::test;

namespace {

class TextTableQuery : public ::testing::Test {
  protected:
    void SetUp() override {
        world_ = std::make_unique<SearchTestWorld>(dir_.path() / "data");
        world_->addViewpoint(0, 0);
        world_->addViewpoint(2, 0);
        world_->link(0, 1);
        world_->write();
    }
    SearchWorldOptions options() const {
        SearchWorldOptions o;
        o.goals = false;
        return o;
    }
    void writeTable(const std::string& role, int dim) const {
        TextTable t;
        t.role = role;
        t.encoder = "a test";
        t.names = {"kettle", "towel"};
        t.embeddings = Eigen::MatrixXf::Zero(2, dim);
        t.embeddings(0, 3) = 1;
        t.embeddings(1, 4) = 1;
        writeTextTable(textTablePath(world_->root(), role), t);
    }
    TempDir dir_;
    std::unique_ptr<SearchTestWorld> world_;
};

TEST_F(TextTableQuery, TheRolesTableGivesTheQuery) {
    {
        const SearchWorld world(world_->root(), "mini", options());
        const Eigen::VectorXf own =
            createWorldEncoder("synth-dino")->encodeText("kettle").normalized();
        EXPECT_TRUE(world.textQuery("synth-dino", "kettle").isApprox(own));
    }
    writeTable("dino", 768);
    const SearchWorld world(world_->root(), "mini", options());
    const Eigen::VectorXf& q = world.textQuery("synth-dino", "kettle");
    EXPECT_FLOAT_EQ(q[3], 1.0f);
    EXPECT_FLOAT_EQ(q.norm(), 1.0f);
    // The clip role has no table: its own text side.
    EXPECT_NEAR(world.textQuery("synth-clip", "kettle").norm(), 1.0f, 1e-5f);
    try {
        world.textQuery("synth-dino", "kettel");
        FAIL() << "an unknown word was accepted";
    } catch (const UsageError& e) {
        EXPECT_NE(std::string(e.what()).find("nearest: kettle"), std::string::npos) << e.what();
    }
}

TEST_F(TextTableQuery, ATableOfAnotherWidthIsRefused) {
    writeTable("dino", 512);
    const SearchWorld world(world_->root(), "mini", options());
    try {
        world.textQuery("synth-dino", "kettle");
        FAIL() << "a table of width 512 was read for a 768 cloud";
    } catch (const DataError& e) {
        EXPECT_NE(std::string(e.what()).find("dino.safetensors"), std::string::npos) << e.what();
    }
}

}  // namespace
