#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "core/errors.h"
#include "core/synthhouse/building_spec.h"
#include "core/synthhouse/catalogue.h"
#include "core/synthhouse/presets.h"

namespace proreff {
namespace {

TEST(SynthCatalogue, HasAtLeast24TargetCategoriesOfThePaper) {
    const auto targets = synthCatalogue().targetCategories();
    EXPECT_GE(targets.size(), 24u);
    for (const char* name :
         {"cup",    "mug",     "bowl",      "vase",         "kettle",  "pot",      "bed",
          "pillow", "towel",   "toilet",    "sink",         "bathtub", "sofa",     "remote",
          "tv",     "monitor", "laptop",    "keyboard",     "book",    "plant",    "lamp",
          "clock",  "bottle",  "microwave", "refrigerator", "shoe",    "backpack", "teddy bear"})
        EXPECT_NE(std::find(targets.begin(), targets.end(), name), targets.end()) << name;
    // Structural surfaces are categories too, but never targets.
    for (const char* name : {"wall", "floor", "ceiling", "door", "stairs"}) {
        EXPECT_TRUE(synthCatalogue().category(name).structural) << name;
        EXPECT_FALSE(synthCatalogue().category(name).target) << name;
    }
}

TEST(SynthCatalogue, SizesAreRealistic) {
    const Catalogue& c = synthCatalogue();
    EXPECT_LT(c.category("cup").size.maxCoeff(), 0.15);
    EXPECT_LT(c.category("remote").size.z(), 0.05);
    EXPECT_GT(c.category("bed").size.y(), 1.8);
    EXPECT_GT(c.category("refrigerator").size.z(), 1.5);
    for (const auto& cat : c.categories)
        if (!cat.structural) {
            EXPECT_GT(cat.size.minCoeff(), 0.0) << cat.name;
        }
}

TEST(SynthCatalogue, RulesNameKnownCategoriesRoomsAndSupports) {
    const Catalogue& c = synthCatalogue();
    EXPECT_GT(c.rules.size(), 40u);
    for (const ObjectRule& r : c.rules) {
        EXPECT_NO_THROW(c.category(r.category)) << r.category;
        for (const auto& room : r.rooms)
            if (room != "*") {
                EXPECT_NO_THROW(c.room(room)) << room;
            }
        for (const auto& s : r.supports)
            if (s != "floor") {
                EXPECT_NO_THROW(c.category(s)) << s;
            }
        if (!r.anchor.empty()) {
            EXPECT_NO_THROW(c.category(r.anchor)) << r.anchor;
        }
        EXPECT_GT(r.probability, 0.0);
        EXPECT_LT(r.probability, 1.0) << r.category << ": rules hold often, not always";
        EXPECT_LE(r.minCount, r.maxCount);
    }
    // Look-alike families (the encoders' table) that the world places together exist here.
    EXPECT_TRUE(c.findCategory("cup") && c.findCategory("mug") && c.findCategory("vase"));
    EXPECT_EQ(c.findCategory("unicorn"), nullptr);
    EXPECT_THROW(c.category("unicorn"), UsageError);
    EXPECT_THROW(c.room("?"), UsageError);
}

TEST(SynthCatalogue, RoomCodesAreMatterportRegionCodes) {
    std::set<std::string> codes;
    for (const auto& r : synthCatalogue().rooms) codes.insert(r.code);
    for (const char* code : {"a", "b", "c", "d", "e", "h", "j", "k", "l", "o", "s", "g", "t", "f"})
        EXPECT_TRUE(codes.count(code)) << code;
    EXPECT_EQ(synthCatalogue().room("k").name, "kitchen");
    EXPECT_EQ(synthCatalogue().room("a").name, "bathroom");
}

TEST(SynthCatalogue, RoomPriorPutsKettlesInKitchens) {
    for (const auto& [name, rooms] : synthCatalogue().categoryRoomPrior()) {
        double sum = 0;
        for (const auto& [room, w] : rooms) sum += w;
        EXPECT_NEAR(sum, 1.0, 1e-9) << name;
        if (name == "kettle") {
            const auto top = std::max_element(rooms.begin(), rooms.end(),
                                              [](auto& a, auto& b) { return a.second < b.second; });
            EXPECT_EQ(top->first, "k");
        }
    }
}

TEST(SynthPresets, PlansHaveTheAgreedShape) {
    const auto tiny = presetPlan("tiny", 1);
    ASSERT_EQ(tiny.size(), 3u);
    EXPECT_EQ(tiny[0].split, "train");
    EXPECT_EQ(tiny[1].split, "val");
    EXPECT_EQ(tiny[2].split, "test");
    int twoFloors = 0;
    for (const auto& p : tiny) twoFloors += p.spec.floors == 2;
    EXPECT_EQ(twoFloors, 1);

    const auto def = presetPlan("default", 1);
    ASSERT_EQ(def.size(), 7u);
    EXPECT_EQ(std::count_if(def.begin(), def.end(), [](auto& p) { return p.split == "train"; }), 3);
    EXPECT_EQ(std::count_if(def.begin(), def.end(), [](auto& p) { return p.split == "test"; }), 3);
    for (const auto& p : def) EXPECT_LE(p.spec.floors, p.split == "test" ? 3 : 2);

    const auto paper = presetPlan("paper", 1);
    ASSERT_EQ(paper.size(), 46u);
    EXPECT_EQ(std::count_if(paper.begin(), paper.end(), [](auto& p) { return p.split == "train"; }),
              20);
    EXPECT_EQ(std::count_if(paper.begin(), paper.end(), [](auto& p) { return p.split == "val"; }),
              6);
    EXPECT_EQ(std::count_if(paper.begin(), paper.end(), [](auto& p) { return p.split == "test"; }),
              20);
    const auto multi =
        std::count_if(paper.begin(), paper.end(), [](auto& p) { return p.spec.floors >= 2; });
    EXPECT_GE(multi, 35) << "mostly multi-floor houses";
    std::set<uint64_t> seeds;
    for (const auto& p : paper) seeds.insert(p.seed);
    EXPECT_EQ(seeds.size(), paper.size());
    EXPECT_NE(presetPlan("paper", 2)[0].seed, paper[0].seed);
    EXPECT_EQ(presetPlan("paper", 1)[5].seed, paper[5].seed);
}

TEST(SynthPresets, UnknownNameListsTheKnownOnes) {
    try {
        presetPlan("huge", 1);
        FAIL() << "no throw";
    } catch (const UsageError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("huge"), std::string::npos);
        for (const char* n : {"tiny", "default", "paper"})
            EXPECT_NE(what.find(n), std::string::npos);
    }
}

TEST(SynthPresets, SpecValidationRejectsBadValues) {
    BuildingSpec s;
    EXPECT_NO_THROW(s.validate());
    s.floors = 0;
    EXPECT_THROW(s.validate(), UsageError);
    s.floors = 5;
    EXPECT_THROW(s.validate(), UsageError);
    s = BuildingSpec{};
    s.minWidth = 13;
    s.maxWidth = 12;
    EXPECT_THROW(s.validate(), UsageError);
    s = BuildingSpec{};
    s.viewpointSpacing = 0.1;
    EXPECT_THROW(s.validate(), UsageError);
}

}  // namespace
}  // namespace proreff
