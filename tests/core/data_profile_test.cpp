// The dataset seam (core/data/data_profile.h): a folder with SynthHouse's manifest is synthetic
// data with the catalogue's targets; any other is Matterport3D data whose targets come from each
// building's .house by the mpcat40 rule.
#include <gtest/gtest.h>

#include <algorithm>

#include "core/data/data_profile.h"
#include "core/errors.h"
#include "core/io/file_bytes.h"
#include "world_test_util.h"

using namespace proreff;
using namespace proreff::test;

namespace {

HouseCategory category(const std::string& name, const std::string& mpcat40) {
    HouseCategory c;
    c.name = name;
    c.mpcat40Name = mpcat40;
    return c;
}

TEST(DataProfile, TheManifestMakesSyntheticDataWithTheCataloguesTargets) {
    TempDir dir;
    const DataProfile real(dir.path());
    EXPECT_EQ(real.kind(), DataKind::Matterport);
    EXPECT_TRUE(real.targetNames().empty());
    EXPECT_TRUE(real.isTarget(category("chair", "chair")));
    EXPECT_FALSE(real.isTarget(category("wall", "wall")));
    EXPECT_FALSE(real.isTarget(category("thing", "void")));

    writeFileAtomic(dir.path() / "synthhouse.json", "{}\n");
    const DataProfile synth(dir.path());
    EXPECT_EQ(synth.kind(), DataKind::Synthetic);
    const std::vector<std::string>& names = synth.targetNames();
    EXPECT_NE(std::find(names.begin(), names.end(), "kettle"), names.end());
    EXPECT_TRUE(synth.isTarget(category("kettle", "objects")));
    // The catalogue decides on SynthHouse data: a labelled non-target is not one.
    EXPECT_FALSE(synth.isTarget(category("stairs", "stairs")));
}

// Matterport data asks targets by their mpcat40 name (the catch-alls objects / misc are none);
// DATA/targets.txt restricts them to its list, the data-wide target names.
TEST(DataProfile, MatterportTargetsAreMpcat40NamesAndTargetsTxtListsThem) {
    TempDir dir;
    const DataProfile real(dir.path());
    EXPECT_EQ(real.targetName(category("office chair", "chair")), "chair");
    EXPECT_EQ(real.targetName(category("kettle", "")), "kettle");
    EXPECT_FALSE(real.isTarget(category("kettle", "objects")));
    EXPECT_FALSE(real.isTarget(category("junk", "misc")));
    EXPECT_TRUE(real.isTarget(category("sofa", "sofa")));

    writeFileAtomic(targetListPath(dir.path()),
                    "# ObjectNav's\nchair\n  sofa  \n\ntv_monitor # screens\n");
    const DataProfile listed(dir.path());
    EXPECT_EQ(listed.targetNames(), (std::vector<std::string>{"chair", "sofa", "tv_monitor"}));
    EXPECT_TRUE(listed.isTarget(category("office chair", "chair")));
    EXPECT_FALSE(listed.isTarget(category("bed", "bed"))) << "not listed";
    EXPECT_FALSE(listed.isTarget(category("wall", "wall")));

    writeFileAtomic(targetListPath(dir.path()), "chair\nsofa\nchair\n");
    try {
        const DataProfile twice(dir.path());
        FAIL() << "a name listed twice is an error";
    } catch (const DataError& e) {
        EXPECT_EQ(e.path(), targetListPath(dir.path()).string());
        EXPECT_NE(std::string(e.what()).find("line 3"), std::string::npos) << e.what();
    }
    writeFileAtomic(targetListPath(dir.path()), "# nothing\n");
    EXPECT_THROW(DataProfile{dir.path()}, DataError);
    // SynthHouse data keeps its catalogue (raw names) whatever a list says.
    writeFileAtomic(dir.path() / "synthhouse.json", "{}\n");
    const DataProfile synth(dir.path());
    EXPECT_EQ(synth.targetName(category("kettle", "objects")), "kettle");
    EXPECT_TRUE(synth.isTarget(category("kettle", "objects")));
}

}  // namespace
