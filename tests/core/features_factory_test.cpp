#include <gtest/gtest.h>

#include "core/errors.h"
#include "core/features/encoder_factory.h"
#include "core/features/look_alikes.h"

namespace proreff {
namespace {

std::string usageMessage(const std::string& spec) {
    try {
        createEncoder(spec);
    } catch (const UsageError& e) {
        return e.what();
    }
    return "";
}

TEST(EncoderFactory, MakesTheStandIns) {
    auto dino = createEncoder("synth-dino");
    EXPECT_EQ(dino->name(), "synth-dino");
    EXPECT_EQ(dino->dim(), 768);
    EXPECT_EQ(dino->gridRows(), 37);
    auto clip = createEncoder("synth-clip");
    EXPECT_EQ(clip->dim(), 512);
    EXPECT_EQ(clip->gridCols(), 14);
    EncoderOptions opts;
    opts.gridRows = 9;
    opts.gridCols = 12;
    opts.categoryRooms = {{"kettle", {{"k", 1.f}}}};
    auto coarse = createEncoder("synth-dino", opts);
    EXPECT_EQ(coarse->gridRows(), 9);
    EXPECT_EQ(coarse->gridCols(), 12);
    EXPECT_FALSE(coarse->encodeText("kettle").isApprox(dino->encodeText("kettle")));
}

TEST(EncoderFactory, UnknownSpecsListTheKnownOnes) {
    const std::string msg = usageMessage("dinov3");
    EXPECT_NE(msg.find("synth-dino"), std::string::npos) << msg;
    EXPECT_NE(msg.find("torchscript:PATH"), std::string::npos) << msg;
    EncoderOptions bad;
    bad.gridRows = -1;
    EXPECT_THROW(createEncoder("synth-dino", bad), UsageError);
}

TEST(EncoderFactory, TorchScriptNeedsARegisteredFactory) {
    registerTorchScriptFactory({});
    EXPECT_EQ(usageMessage("torchscript:/tmp/m.pt"), "torchscript encoder not built");
    std::string seen;
    int seenGrid = -1;
    registerTorchScriptFactory([&](const std::string& path, int grid) {
        seen = path;
        seenGrid = grid;
        return createEncoder("synth-clip");
    });
    auto enc = createEncoder("torchscript:/tmp/model.pt");
    EXPECT_EQ(seen, "/tmp/model.pt");
    EXPECT_EQ(seenGrid, 0);
    EXPECT_EQ(enc->dim(), 512);
    EncoderOptions sixteen;
    sixteen.gridRows = sixteen.gridCols = 16;
    createEncoder("torchscript:/tmp/model.pt", sixteen);
    EXPECT_EQ(seenGrid, 16) << "--grid reaches the TorchScript factory";
    EncoderOptions oblong;
    oblong.gridRows = 9;
    oblong.gridCols = 12;
    EXPECT_THROW(createEncoder("torchscript:/tmp/model.pt", oblong), UsageError);
    EXPECT_THROW(createEncoder("torchscript:"), UsageError);
    registerTorchScriptFactory({});
}

TEST(LookAlikes, FamiliesFromOneTable) {
    EXPECT_EQ(normalizeCategoryName("  Coffee__Table#Top "), "coffee table top");
    EXPECT_TRUE(areLookAlikes("cup", "Mug"));
    EXPECT_TRUE(areLookAlikes("kettle", "pot"));
    EXPECT_TRUE(areLookAlikes("monitor", "tv"));
    EXPECT_TRUE(areLookAlikes("towel", "pillow"));
    EXPECT_FALSE(areLookAlikes("cup", "cup"));
    EXPECT_FALSE(areLookAlikes("cup", "kettle"));
    EXPECT_FALSE(areLookAlikes("wall", "floor"));
    EXPECT_EQ(lookAlikeFamilyOf("zorblax"), "");
    size_t members = 0;
    for (const auto& f : lookAlikeFamilies()) {
        EXPECT_GE(f.members.size(), 2u) << f.name;
        for (const auto& m : f.members) {
            EXPECT_EQ(lookAlikeFamilyOf(m), f.name) << m << " is in two families";
            ++members;
        }
    }
    EXPECT_GT(members, 40u);
}

}  // namespace
}  // namespace proreff
