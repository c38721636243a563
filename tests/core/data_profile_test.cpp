// The dataset seam (core/data/data_profile.h): a folder with SynthHouse's manifest is synthetic
// data with the catalogue's targets; any other is Matterport3D data whose targets come from each
// building's .house by the mpcat40 rule.
#include <gtest/gtest.h>

#include <algorithm>

#include "core/data/data_profile.h"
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

}  // namespace
