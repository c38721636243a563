#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <vector>

#include "core/matterport/house_file.h"
#include "core/matterport/house_lookup.h"
#include "matterport_test_util.h"

using namespace proreff;
using proreff::testing::expectDataError;
using proreff::testing::TempDir;

namespace {

// A small house in the real format: 2 levels, 3 regions, 1 portal, 1 surface, 2 vertices,
// 2 panoramas, 1 image, 2 categories, 3 objects, 1 segment.
const std::vector<std::string> kHouseLines = {
    "ASCII 1.1",
    "H  testhouse  house  1 2 2 1 1 3 2 3 1 2  0 0 0 0 0  -1 -2 -0.5  10 8 6  0 0 0 0 0",
    "L  0  2  -  4.5 3 0.1  -1 -2 -0.5  10 8 2.6  0 0 0 0 0",
    "L  1  1  upstairs  4.5 3 2.9  -1 -2 2.5  10 8 6  0 0 0 0 0",
    "R  0 0  0 0  k  2 3 0.2  0 0 -0.1  4 6 2.5  2.4  0 0 0 0",
    "R  1 0  0 0  l  7 3 0.2  4 0 -0.1  10 6 2.5  2.6  0 0 0 0",
    "R  2 1  0 0  b  3 3 3  0 0 2.7  6 6 5.5  2.5  0 0 0 0",
    "P  0 0 1  door  4 2 0  4 3 2.1  0 0 0 0",
    "S  0 0 0  floor  2 3 0  0 0 1  0 0 -0.1  4 6 0  0 0 0 0 0",
    "V  0 0  -  0 0 0  0 0 1  0 0 0",
    "V  1 0  -  4 0 0  0 0 1  0 0 0",
    "P  pano0abc  0 0  0  2 3 1.5  0 0 0 0 0",
    "P  pano1def  1 2  0  3 4 4.3  0 0 0 0 0",
    "I  0 0  pano0abc 1 0  1 0 0 2  0 1 0 3  0 0 1 1.5  0 0 0 1  1075 0 629  0 1075 522  0 0 1"
    "  1280 1024  2 3 1.5  0 0 0 0 0",
    "C  0  17 kitchen#counter  26 counter  0 0 0 0 0",
    "C  1  312 kettle  40 misc  0 0 0 0 0",
    "O  0 0 0  1 1 0.45  1 0 0  0 1 0  1.2 0.3 0.45  0 0 0 0 0 0 0 0",
    "O  1 0 1  1.2 1.1 1.0  0.7071 0.7071 0  -0.7071 0.7071 0  0.1 0.08 0.12  0 0 0 0 0 0 0 0",
    "O  2 -1 -1  5 5 5  1 0 0  0 1 0  0 0 0  0 0 0 0 0 0 0 0",
    "E  0 0 1234 0.5  1 1 0.45  0 0 0  2 2 0.9  0 0 0 0 0",
};

std::string join(const std::vector<std::string>& lines, const std::string& eol = "\n") {
    std::string s;
    for (const auto& l : lines) s += l + eol;
    return s;
}

// The sample with line `index` (0-based) replaced; an empty replacement removes the line.
std::string withLine(size_t index, const std::string& replacement) {
    std::vector<std::string> lines = kHouseLines;
    if (replacement.empty())
        lines.erase(lines.begin() + static_cast<long>(index));
    else
        lines[index] = replacement;
    return join(lines);
}

void expectBad(const std::string& text, std::initializer_list<std::string> parts) {
    expectDataError([&] { parseHouse(text, "bad.house"); }, parts);
    // Every message names the file.
    expectDataError([&] { parseHouse(text, "bad.house"); }, {"bad.house: "});
}

void expectSameHouse(const House& a, const House& b) {
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.label, b.label);
    EXPECT_EQ(a.boxMin, b.boxMin);
    EXPECT_EQ(a.boxMax, b.boxMax);
    ASSERT_EQ(a.levels.size(), b.levels.size());
    for (size_t i = 0; i < a.levels.size(); ++i) {
        EXPECT_EQ(a.levels[i].index, b.levels[i].index);
        EXPECT_EQ(a.levels[i].label, b.levels[i].label);
        EXPECT_EQ(a.levels[i].position, b.levels[i].position);
        EXPECT_EQ(a.levels[i].boxMin, b.levels[i].boxMin);
        EXPECT_EQ(a.levels[i].boxMax, b.levels[i].boxMax);
    }
    ASSERT_EQ(a.regions.size(), b.regions.size());
    for (size_t i = 0; i < a.regions.size(); ++i) {
        EXPECT_EQ(a.regions[i].index, b.regions[i].index);
        EXPECT_EQ(a.regions[i].level, b.regions[i].level);
        EXPECT_EQ(a.regions[i].label, b.regions[i].label);
        EXPECT_EQ(a.regions[i].position, b.regions[i].position);
        EXPECT_EQ(a.regions[i].boxMin, b.regions[i].boxMin);
        EXPECT_EQ(a.regions[i].boxMax, b.regions[i].boxMax);
        EXPECT_EQ(a.regions[i].height, b.regions[i].height);
    }
    ASSERT_EQ(a.categories.size(), b.categories.size());
    for (size_t i = 0; i < a.categories.size(); ++i) {
        EXPECT_EQ(a.categories[i].index, b.categories[i].index);
        EXPECT_EQ(a.categories[i].mappingIndex, b.categories[i].mappingIndex);
        EXPECT_EQ(a.categories[i].name, b.categories[i].name);
        EXPECT_EQ(a.categories[i].mpcat40Index, b.categories[i].mpcat40Index);
        EXPECT_EQ(a.categories[i].mpcat40Name, b.categories[i].mpcat40Name);
    }
    ASSERT_EQ(a.objects.size(), b.objects.size());
    for (size_t i = 0; i < a.objects.size(); ++i) {
        EXPECT_EQ(a.objects[i].index, b.objects[i].index);
        EXPECT_EQ(a.objects[i].region, b.objects[i].region);
        EXPECT_EQ(a.objects[i].category, b.objects[i].category);
        EXPECT_EQ(a.objects[i].center, b.objects[i].center);
        EXPECT_EQ(a.objects[i].axis0, b.objects[i].axis0);
        EXPECT_EQ(a.objects[i].axis1, b.objects[i].axis1);
        EXPECT_EQ(a.objects[i].radii, b.objects[i].radii);
    }
    ASSERT_EQ(a.panoramas.size(), b.panoramas.size());
    for (size_t i = 0; i < a.panoramas.size(); ++i) {
        EXPECT_EQ(a.panoramas[i].name, b.panoramas[i].name);
        EXPECT_EQ(a.panoramas[i].index, b.panoramas[i].index);
        EXPECT_EQ(a.panoramas[i].region, b.panoramas[i].region);
        EXPECT_EQ(a.panoramas[i].position, b.panoramas[i].position);
    }
}

}  // namespace

TEST(HouseFile, ParsesRealFormat) {
    const House h = parseHouse(join(kHouseLines), "test.house");
    EXPECT_EQ(h.name, "testhouse");
    EXPECT_EQ(h.label, "house");
    EXPECT_EQ(h.boxMin, Eigen::Vector3d(-1, -2, -0.5));
    EXPECT_EQ(h.boxMax, Eigen::Vector3d(10, 8, 6));

    ASSERT_EQ(h.levels.size(), 2u);
    EXPECT_EQ(h.levels[0].label, "");  // "-" is "no label"
    EXPECT_EQ(h.levels[1].label, "upstairs");
    EXPECT_EQ(h.levels[1].index, 1);
    EXPECT_EQ(h.levels[1].position, Eigen::Vector3d(4.5, 3, 2.9));
    EXPECT_EQ(h.levels[1].boxMin, Eigen::Vector3d(-1, -2, 2.5));

    ASSERT_EQ(h.regions.size(), 3u);
    EXPECT_EQ(h.regions[0].label, "k");
    EXPECT_EQ(h.regions[1].label, "l");
    EXPECT_EQ(h.regions[2].label, "b");
    EXPECT_EQ(h.regions[2].level, 1);
    EXPECT_EQ(h.regions[1].level, 0);
    EXPECT_EQ(h.regions[1].position, Eigen::Vector3d(7, 3, 0.2));
    EXPECT_EQ(h.regions[1].boxMin, Eigen::Vector3d(4, 0, -0.1));
    EXPECT_EQ(h.regions[1].boxMax, Eigen::Vector3d(10, 6, 2.5));
    EXPECT_DOUBLE_EQ(h.regions[1].height, 2.6);

    ASSERT_EQ(h.categories.size(), 2u);
    EXPECT_EQ(h.categories[0].name, "kitchen counter");  // '#' is a space
    EXPECT_EQ(h.categories[0].mappingIndex, 17);
    EXPECT_EQ(h.categories[0].mpcat40Index, 26);
    EXPECT_EQ(h.categories[0].mpcat40Name, "counter");
    EXPECT_EQ(h.categories[1].name, "kettle");

    ASSERT_EQ(h.objects.size(), 3u);
    const HouseObject& kettle = h.objects[1];
    EXPECT_EQ(kettle.region, 0);
    EXPECT_EQ(kettle.category, 1);
    EXPECT_EQ(h.categories[kettle.category].name, "kettle");
    EXPECT_EQ(kettle.center, Eigen::Vector3d(1.2, 1.1, 1.0));
    EXPECT_EQ(kettle.axis0, Eigen::Vector3d(0.7071, 0.7071, 0));
    EXPECT_EQ(kettle.axis1, Eigen::Vector3d(-0.7071, 0.7071, 0));
    EXPECT_EQ(kettle.radii, Eigen::Vector3d(0.1, 0.08, 0.12));
    EXPECT_EQ(h.objects[2].region, -1);
    EXPECT_EQ(h.objects[2].category, -1);

    // The portal line (P after R) is not a panorama; both panorama lines (P after V) are.
    ASSERT_EQ(h.panoramas.size(), 2u);
    EXPECT_EQ(h.panoramas[0].name, "pano0abc");
    EXPECT_EQ(h.panoramas[0].region, 0);
    EXPECT_EQ(h.panoramas[1].name, "pano1def");
    EXPECT_EQ(h.panoramas[1].index, 1);
    EXPECT_EQ(h.panoramas[1].region, 2);
    EXPECT_EQ(h.regions[h.panoramas[1].region].level, 1);
    EXPECT_EQ(h.panoramas[1].position, Eigen::Vector3d(3, 4, 4.3));
}

TEST(HouseFile, AcceptsCrlfAndBlankLines) {
    std::vector<std::string> lines = kHouseLines;
    lines.insert(lines.begin() + 5, "   ");
    const House h = parseHouse(join(lines, "\r\n"), "crlf.house");
    EXPECT_EQ(h.regions.size(), 3u);
    EXPECT_EQ(h.objects.size(), 3u);
    EXPECT_EQ(h.panoramas[1].name, "pano1def");
}

TEST(HouseFile, PanoramasDirectlyAfterPortals) {
    // No surfaces or vertices: the first #portals P lines are portals, the rest panoramas.
    const std::string text =
        "ASCII 1.1\n"
        "H  x  -  0 1 0 0 0 0 0 2 2 1  0 0 0 0 0  0 0 0  1 1 1  0 0 0 0 0\n"
        "L  0  2  -  0 0 0  0 0 0  1 1 1  0 0 0 0 0\n"
        "R  0 0  0 0  k  0 0 0  0 0 0  1 1 1  1  0 0 0 0\n"
        "R  1 0  0 0  h  0 0 0  0 0 0  1 1 1  1  0 0 0 0\n"
        "P  0 0 1  door  0 0 0  1 1 1  0 0 0 0\n"
        "P  1 1 -1  -  0 0 0  1 1 1  0 0 0 0\n"
        "P  p0  0 1  0  0.5 0.5 1.5  0 0 0 0 0\n";
    const House h = parseHouse(text, "portals.house");
    ASSERT_EQ(h.panoramas.size(), 1u);
    EXPECT_EQ(h.panoramas[0].name, "p0");
    EXPECT_EQ(h.panoramas[0].region, 1);
    EXPECT_EQ(h.label, "");
}

TEST(HouseFile, RoundTripsThroughFile) {
    House h;
    h.name = "synth_0001";
    h.label = "house";
    h.boxMin = {-0.1, -0.2, -0.3};
    h.boxMax = {12.345678901234, 9.87654321, 6.1};
    for (int i = 0; i < 2; ++i) {
        HouseLevel l;
        l.index = i;
        l.label = i == 0 ? "" : "L1";
        l.position = {1.0 / 3.0, 2.0 / 7.0, 2.8 * i};
        l.boxMin = {0, 0, 2.8 * i};
        l.boxMax = {12, 9, 2.8 * (i + 1)};
        h.levels.push_back(l);
    }
    const char* labels[] = {"k", "l", "b", "h"};
    for (int i = 0; i < 4; ++i) {
        HouseRegion r;
        r.index = i;
        r.level = i / 2;
        r.label = labels[i];
        r.position = {i + 0.5, i * 1e-7, -1e-300};
        r.boxMin = {double(i), 0, 0};
        r.boxMax = {i + 1.0, 3, 2.5};
        r.height = 2.5 + i * 0.01;
        h.regions.push_back(r);
    }
    for (int i = 0; i < 3; ++i) {
        HouseCategory c;
        c.index = i;
        c.mappingIndex = 100 + i;
        c.name = i == 0 ? "coffee table" : i == 1 ? "kettle" : "";
        c.mpcat40Index = i == 2 ? -1 : 5 + i;
        c.mpcat40Name = i == 0 ? "table" : i == 1 ? "misc" : "";
        h.categories.push_back(c);
    }
    for (int i = 0; i < 5; ++i) {
        HouseObject o;
        o.index = i;
        o.region = i == 4 ? -1 : i % 4;
        o.category = i % 3;
        o.center = {0.1 * i, 0.2 * i, 0.3 * i};
        o.axis0 = Eigen::Vector3d(std::cos(0.3 * i), std::sin(0.3 * i), 0);
        o.axis1 = Eigen::Vector3d(-std::sin(0.3 * i), std::cos(0.3 * i), 0);
        o.radii = {0.05, 0.07 + i, 0.123456789};
        h.objects.push_back(o);
    }
    for (int i = 0; i < 3; ++i) {
        HousePanorama p;
        p.name = "vp" + std::to_string(i) + "deadbeef";
        p.index = i;
        p.region = i;
        p.position = {i * 2.1, 1.5, 1.49};
        h.panoramas.push_back(p);
    }
    TempDir dir;
    const auto path = dir.path() / "nested" / "house_segmentations" / "synth_0001.house";
    writeHouseFile(path, h);
    ASSERT_TRUE(std::filesystem::exists(path));
    // Written atomically: only the final file is left.
    EXPECT_EQ(std::distance(std::filesystem::directory_iterator(path.parent_path()),
                            std::filesystem::directory_iterator()),
              1);
    const House back = readHouseFile(path);
    expectSameHouse(h, back);

    // The text really is the format: header, H line with the counts, records by letter.
    std::ifstream in(path);
    std::string header, hline;
    std::getline(in, header);
    std::getline(in, hline);
    EXPECT_EQ(header, "ASCII 1.1");
    std::istringstream hs(hline);
    std::vector<std::string> f{std::istream_iterator<std::string>(hs), {}};
    ASSERT_EQ(f.size(), 29u);
    EXPECT_EQ(f[4], "3");   // panoramas
    EXPECT_EQ(f[8], "5");   // objects
    EXPECT_EQ(f[9], "3");   // categories
    EXPECT_EQ(f[10], "4");  // regions
    EXPECT_EQ(f[12], "2");  // levels
}

TEST(HouseFile, ParsedSampleRoundTrips) {
    const House h = parseHouse(join(kHouseLines), "test.house");
    const House back = parseHouse(formatHouse(h, "x.house"), "x.house");
    expectSameHouse(h, back);
    EXPECT_NE(formatHouse(h, "x.house").find(" kitchen#counter "), std::string::npos);
}

TEST(HouseFile, MissingFile) {
    TempDir dir;
    expectDataError([&] { readHouseFile(dir.path() / "nope.house"); }, {"nope.house", "not found"});
}

TEST(HouseFile, RejectsBadHeader) {
    expectBad("", {"empty"});
    expectBad("ASCII 1.0\n", {"line 1", "1.1"});
    expectBad("PLY 1.1\n", {"line 1", "ASCII 1.1"});
    expectBad("ASCII 1.1\n", {"no H line"});
    expectBad(withLine(1, "L  0  2  -  4.5 3 0.1  -1 -2 -0.5  10 8 2.6  0 0 0 0 0"),
              {"line 2", "H line"});
    expectBad(withLine(1, "H  testhouse  house  1 2 2 1 1 3 2 3 1 2  0 0 0 0 0  -1 -2 -0.5"),
              {"line 2", "H line has 21 fields, expected 29"});
    expectBad(
        withLine(1, "H  t  h  1 2 2 1 1 3 two 3 1 2  0 0 0 0 0  -1 -2 -0.5  10 8 6  0 0 0 0 0"),
        {"line 2", "'two'", "not an integer"});
    expectBad(
        withLine(1, "H  t  h  1 2 2 1 1 3 2 -3 1 2  0 0 0 0 0  -1 -2 -0.5  10 8 6  0 0 0 0 0"),
        {"line 2", "negative number of regions"});
}

TEST(HouseFile, RejectsUnknownLineType) {
    expectBad(withLine(8, "X  0 0 0  floor  2 3 0  0 0 1  0 0 -0.1  4 6 0  0 0 0 0 0"),
              {"line 9", "unknown line type 'X'"});
    expectBad(withLine(8, "SS  0 0 0  floor  2 3 0  0 0 1  0 0 -0.1  4 6 0  0 0 0 0 0"),
              {"line 9", "unknown line type 'SS'"});
    expectBad(withLine(8,
                       "H  testhouse  house  1 2 2 1 1 3 2 3 1 2  0 0 0 0 0  -1 -2 -0.5  10 8 6"
                       "  0 0 0 0 0"),
              {"line 9", "second H line"});
}

TEST(HouseFile, RejectsWrongFieldCounts) {
    expectBad(withLine(2, "L  0  2  -  4.5 3 0.1  -1 -2 -0.5  10 8 2.6  0 0 0 0"),
              {"line 3", "level line has 17 fields, expected 18"});
    expectBad(withLine(4, "R  0 0  0 0  k  2 3 0.2  0 0 -0.1  4 6 2.5  2.4  0 0 0 0 0"),
              {"line 5", "region line has 21 fields, expected 20"});
    // Skipped records are checked too.
    expectBad(withLine(8, "S  0 0 0  floor  2 3 0  0 0 1  0 0 -0.1  4 6 0  0 0 0 0"),
              {"line 9", "surface line has 21 fields, expected 22"});
    expectBad(withLine(9, "V  0 0  -  0 0 0  0 0 1  0 0"), {"line 10", "vertex"});
    expectBad(withLine(13, "I  0 0  pano0abc 1 0  1 0 0 2"), {"line 14", "image line has 10"});
    expectBad(withLine(19, "E  0 0 1234 0.5  1 1 0.45  0 0 0  2 2 0.9"), {"line 20", "segment"});
    expectBad(withLine(14, "C  0  17 kitchen counter  26 counter  0 0 0 0 0"),
              {"line 15", "category line has 12 fields, expected 11"});
    expectBad(withLine(16, "O  0 0 0  1 1 0.45  1 0 0  0 1 0  1.2 0.3 0.45"),
              {"line 17", "object line has 16 fields"});
    expectBad(withLine(11, "P  pano0abc  0 0  0  2 3 1.5  0 0 0 0"),
              {"line 12", "panorama line has 12 fields, expected 13"});
}

TEST(HouseFile, PortalCountDecidesWhatAPLineIs) {
    // The H line announces 1 portal, but the P line after the regions is a panorama's.
    expectBad(withLine(7, "P  pano0abc  0 0  0  2 3 1.5  0 0 0 0 0"),
              {"line 8", "portal line has 13 fields, expected 15", "announces 1 portals"});
}

TEST(HouseFile, RejectsNonNumericFields) {
    expectBad(withLine(4, "R  0 0  0 0  k  2 three 0.2  0 0 -0.1  4 6 2.5  2.4  0 0 0 0"),
              {"line 5", "field 8", "'three'", "not a finite number"});
    expectBad(withLine(16, "O  0 0 0  1 1 nan  1 0 0  0 1 0  1.2 0.3 0.45  0 0 0 0 0 0 0 0"),
              {"line 17", "'nan'"});
    expectBad(withLine(16, "O  0 0 0  1 1 0.45  1 0 0  0 1 0  1.2 0.3 inf  0 0 0 0 0 0 0 0"),
              {"line 17", "'inf'"});
    expectBad(withLine(16, "O  0 0.5 0  1 1 0.45  1 0 0  0 1 0  1.2 0.3 0.45  0 0 0 0 0 0 0 0"),
              {"line 17", "'0.5'", "not an integer"});
    expectBad(withLine(16, "O  0 0 0  1 1 0.45  1 0 0  0 1 0  1.2 0.3 0.45  0 0 0 x 0 0 0 0"),
              {"line 17", "'x'"});
    expectBad(withLine(9, "V  0 0  -  0 0 0  0 0 1  0 0 zero"), {"line 10", "'zero'"});
}

TEST(HouseFile, RejectsIndicesOutOfRange) {
    expectBad(withLine(16, "O  0 3 0  1 1 0.45  1 0 0  0 1 0  1.2 0.3 0.45  0 0 0 0 0 0 0 0"),
              {"line 17", "object region 3 is out of range"});
    expectBad(withLine(16, "O  0 0 2  1 1 0.45  1 0 0  0 1 0  1.2 0.3 0.45  0 0 0 0 0 0 0 0"),
              {"line 17", "object category 2 is out of range"});
    expectBad(withLine(16, "O  0 -2 0  1 1 0.45  1 0 0  0 1 0  1.2 0.3 0.45  0 0 0 0 0 0 0 0"),
              {"line 17", "object region -2"});
    expectBad(withLine(4, "R  0 2  0 0  k  2 3 0.2  0 0 -0.1  4 6 2.5  2.4  0 0 0 0"),
              {"line 5", "region level 2 is out of range"});
    expectBad(withLine(12, "P  pano1def  1 3  0  3 4 4.3  0 0 0 0 0"),
              {"line 13", "panorama region 3"});
    expectBad(withLine(7, "P  0 0 7  door  4 2 0  4 3 2.1  0 0 0 0"),
              {"line 8", "portal region 7"});
    expectBad(withLine(19, "E  0 3 1234 0.5  1 1 0.45  0 0 0  2 2 0.9  0 0 0 0 0"),
              {"line 20", "segment object 3"});
    // A record's own index must count up in file order.
    expectBad(withLine(5, "R  5 0  0 0  l  7 3 0.2  4 0 -0.1  10 6 2.5  2.6  0 0 0 0"),
              {"line 6", "region index 5, expected 1"});
}

TEST(HouseFile, RejectsCountsThatDisagree) {
    // One object line fewer than the H line announces.
    expectBad(withLine(18, ""), {"line 2", "announces 3 objects, the file has 2"});
    // One region line more.
    std::vector<std::string> lines = kHouseLines;
    lines.insert(lines.begin() + 7, "R  3 1  0 0  b  3 3 3  0 0 2.7  6 6 5.5  2.5  0 0 0 0");
    expectBad(join(lines), {"line 8", "more region lines (R) than the H line announces (3)"});
    // No segment line at all.
    expectBad(withLine(19, ""), {"announces 1 segments, the file has 0"});
}

TEST(HouseFile, RejectsRecordsOutOfOrder) {
    std::vector<std::string> lines = kHouseLines;
    std::swap(lines[16], lines[14]);  // an O line before the C lines
    expectBad(join(lines), {"line 16", "category line after the object lines"});
}

TEST(HouseFile, WriterRejectsWhatTheFormatCannotHold) {
    House h = parseHouse(join(kHouseLines), "t.house");
    TempDir dir;
    const auto path = dir.path() / "w.house";
    {
        House b = h;
        b.regions[0].label = "living room";
        expectDataError([&] { writeHouseFile(path, b); }, {"w.house", "whitespace"});
    }
    {
        House b = h;
        b.objects[0].category = 7;
        expectDataError([&] { writeHouseFile(path, b); }, {"w.house", "object category 7"});
    }
    {
        House b = h;
        b.regions[1].level = 2;
        expectDataError([&] { writeHouseFile(path, b); }, {"region level 2"});
    }
    {
        House b = h;
        b.objects[1].radii.x() = std::nan("");
        expectDataError([&] { writeHouseFile(path, b); }, {"object radii is not finite"});
    }
    {
        House b = h;
        b.categories[0].name = "a#b";
        expectDataError([&] { writeHouseFile(path, b); }, {"'#'"});
    }
    EXPECT_FALSE(std::filesystem::exists(path));
}

TEST(HouseLookup, ObjectAndRegionOfAPoint) {
    House h;
    HouseRegion kitchen;
    kitchen.label = "k";
    kitchen.boxMin = {0, 0, 0};
    kitchen.boxMax = {4, 4, 3};
    HouseRegion house = kitchen;
    house.label = "z";
    house.boxMax = {10, 10, 3};
    h.regions = {house, kitchen};
    HouseObject table, kettle;
    table.center = {2, 2, 0.4};
    table.radii = {0.8, 0.5, 0.4};
    kettle.center = {2, 2, 0.9};
    kettle.radii = {0.1, 0.1, 0.12};
    kettle.axis0 = Eigen::Vector3d(1, 1, 0).normalized();  // turned 45 degrees
    kettle.axis1 = Eigen::Vector3d(-1, 1, 0).normalized();
    h.objects = {table, kettle};
    EXPECT_EQ(objectAt(h, {2, 2, 0.9}), 1) << "the smaller of two boxes holding it";
    EXPECT_EQ(objectAt(h, {2.5, 2.2, 0.3}), 0);
    // 0.12 m along y: outside an axis-aligned box of half-width 0.1, inside the turned one.
    EXPECT_EQ(objectAt(h, {2.0, 2.12, 0.9}, 0.0), 1) << "the box's own axes";
    EXPECT_EQ(objectAt(h, {2.1, 2.1, 0.9}, 0.0), -1) << "0.14 m along the turned axis";
    EXPECT_EQ(objectAt(h, {8, 8, 1}), -1);
    EXPECT_EQ(regionAt(h, {1, 1, 1}), 1);
    EXPECT_EQ(regionAt(h, {8, 8, 1}), 0);
    EXPECT_EQ(regionAt(h, {8, 8, 5}), -1);
    EXPECT_EQ(regionName("k"), "kitchen");
    EXPECT_EQ(regionName("a"), "bathroom");
    EXPECT_EQ(regionName("q?"), "q?");
}
