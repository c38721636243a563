// The training log (core/field/training_log.h): records read back, a cut last line skipped and
// reported, a bad line in the middle named, truncation by step.
#include <gtest/gtest.h>

#include <fstream>

#include "core/errors.h"
#include "core/field/training_log.h"
#include "world_test_util.h"

using namespace proreff;
using namespace proreff::test;

TEST(TrainingLog, RecordsRoundTripAndACutLastLineIsSkipped) {
    TempDir dir;
    const auto log = dir.path() / "m.log.jsonl";
    appendTrainingLog(
        log,
        {{"kind", "train"}, {"step", 5}, {"epoch", 0.5}, {"triplets", 2e5}, {"train_loss", 0.25}});
    appendTrainingLog(log, {{"kind", "val"},
                            {"step", 10},
                            {"epoch", 1.0},
                            {"triplets", 4e5},
                            {"val_loss", -0.1},
                            {"val_loss_world", nullptr}});
    {
        std::ofstream out(log, std::ios::app);
        out << R"({"kind":"train","step":15,"ep)";  // killed while writing
    }
    bool cut = false;
    const auto records = readTrainingLog(log, &cut);
    EXPECT_TRUE(cut);
    ASSERT_EQ(records.size(), 2u);
    EXPECT_EQ(records[0].kind, "train");
    EXPECT_EQ(records[0].step, 5);
    EXPECT_DOUBLE_EQ(*records[0].trainLoss, 0.25);
    EXPECT_FALSE(records[0].valLoss.has_value());
    EXPECT_DOUBLE_EQ(*records[1].valLoss, -0.1);
    EXPECT_FALSE(records[1].valLossWorld.has_value());  // null reads as absent
    EXPECT_DOUBLE_EQ(records[1].triplets, 4e5);

    truncateTrainingLog(log, 5);
    const auto kept = readTrainingLog(log, &cut);
    EXPECT_FALSE(cut);
    ASSERT_EQ(kept.size(), 1u);
    EXPECT_EQ(kept[0].step, 5);
}

TEST(TrainingLog, ABadLineInTheMiddleIsNamed) {
    TempDir dir;
    const auto log = dir.path() / "m.log.jsonl";
    std::ofstream(log) << "{\"kind\":\"train\",\"step\":1,\"epoch\":0,\"triplets\":1}\n"
                       << "not json\n"
                       << "{\"kind\":\"train\",\"step\":2,\"epoch\":0,\"triplets\":2}\n";
    try {
        readTrainingLog(log);
        ADD_FAILURE() << "a bad line was accepted";
    } catch (const DataError& e) {
        EXPECT_NE(std::string(e.what()).find(log.string()), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("line 2"), std::string::npos) << e.what();
    }
    EXPECT_THROW(readTrainingLog(dir.path() / "absent.log.jsonl"), DataError);
}
