#include <gtest/gtest.h>

#include "core/errors.h"
#include "core/field/align_model.h"
#include "core/field/field_model.h"

using namespace proreff;

TEST(FieldLayout, ParameterCountAndShapesForE768) {
    const FieldModel f(768);
    // 771*256+256 + 4*(256*256+256) + (1027*256+256) + 2*(256*256+256) + (256*769+769).
    // DEPENDENCIES.md's 987,393 is this minus one 256x256 layer (a 7-layer trunk).
    EXPECT_EQ(f.parameterCount(), 1053185u);
    const auto& t = f.tensors();
    ASSERT_EQ(t.size(), 18u);
    const std::vector<std::vector<int>> shapes = {
        {256, 771}, {256}, {256, 256}, {256}, {256, 256},  {256},
        {256, 256}, {256}, {256, 256}, {256}, {256, 1027}, {256},
        {256, 256}, {256}, {256, 256}, {256}, {769, 256},  {769}};
    std::size_t offset = 0;
    for (std::size_t i = 0; i < t.size(); ++i) {
        EXPECT_EQ(t[i].shape, shapes[i]) << t[i].name;
        EXPECT_EQ(t[i].offset, offset) << t[i].name;
        offset += t[i].size;
    }
    EXPECT_EQ(t[0].name, "layers.0.weight");
    EXPECT_EQ(t[11].name, "layers.5.bias");
    EXPECT_EQ(t[16].name, "head.weight");
    EXPECT_EQ(t[17].name, "head.bias");
}

TEST(FieldLayout, AlignmentNetworkShapes) {
    const AlignModel g(768);
    EXPECT_EQ(g.parameterCount(), 1539u * 256 + 256 + 256 * 256 + 256 + 3 * 256 + 3);
    EXPECT_EQ(g.tensor("layers.0.weight").cols(), 1539);
    EXPECT_EQ(g.tensor("layers.2.weight").rows(), 3);
    const FieldModel clip(512);
    EXPECT_EQ(clip.tensor("layers.0.weight").cols(), 515);
    EXPECT_EQ(clip.tensor("head.bias").rows(), 513);
}

TEST(FieldLayout, RejectsBadNamesAndSizes) {
    const FieldModel f(8);
    EXPECT_THROW(f.tensor("layers.9.weight"), UsageError);
    EXPECT_THROW(FieldModel(0), UsageError);
}

TEST(FieldLayout, InitialisationIsSeeded) {
    EXPECT_EQ(FieldModel(8, 5).parameters(), FieldModel(8, 5).parameters());
    EXPECT_NE(FieldModel(8, 5).parameters(), FieldModel(8, 6).parameters());
    const AlignModel g(8);
    EXPECT_LE(g.tensor("layers.2.weight").cwiseAbs().maxCoeff(), 1e-4f);
}
