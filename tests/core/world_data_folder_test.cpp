#include <gtest/gtest.h>

#include "tests/real_data.h"

#include <fstream>

#include "core/errors.h"
#include "core/io/file_bytes.h"
#include "core/matterport/images.h"  // houseFilePath
#include "core/world/connectivity.h"
#include "core/world/data_folder.h"
#include "tests/core/world_test_util.h"

using namespace proreff;
using namespace proreff::test;
namespace fs = std::filesystem;

namespace {

void writeText(const fs::path& file, const std::string& text) {
    fs::create_directories(file.parent_path());
    std::ofstream(file, std::ios::binary) << text;
}

/// A data folder with scans a, b, c (tiny graphs), splits train = a b, test = c.
void makeDataFolder(const fs::path& root) {
    const auto graph = makeViewpoints({{0, 0, 1.5}, {2, 0, 1.5}});
    for (const char* scan : {"a", "b", "c"}) writeConnectivity(connectivityPath(root, scan), graph);
    writeScanList(scanListPath(root), {"a", "b", "c"});
    writeScanList(splitListPath(root, "train"), {"a", "b"});
    writeScanList(splitListPath(root, "test"), {"c"});
}

template <typename F>
std::string dataErrorPath(F&& f) {
    try {
        f();
    } catch (const DataError& e) {
        return e.path();
    }
    return "<no DataError>";
}

}  // namespace

TEST(WorldDataFolder, Layout) {
    const fs::path root = "/data";
    EXPECT_EQ(connectivityPath(root, "x1"), fs::path("/data/connectivity/x1_connectivity.json"));
    EXPECT_EQ(houseFilePath(root, "x1"), fs::path("/data/x1/house_segmentations/x1.house"));
    EXPECT_EQ(scanListPath(root), fs::path("/data/scans.txt"));
    EXPECT_EQ(splitListPath(root, "val"), fs::path("/data/scenes_val.txt"));
}

TEST(WorldDataFolder, ReadsRealSplitLists) {
    PROREFF_REQUIRE_REAL_DATA();
    const fs::path splits = realDataDir() / "matterport_splits";
    EXPECT_EQ(readScanList(splits / "scenes_train.txt").size(), 61u);
    EXPECT_EQ(readScanList(splits / "scenes_val.txt").size(), 11u);
    EXPECT_EQ(readScanList(splits / "scenes_test.txt").size(), 18u);
    EXPECT_EQ(readScanList(splits / "scenes_train.txt").front(), "17DRP5sb8fy");
}

TEST(WorldDataFolder, ScanListTrimsAndSkipsCommentsAndBlankLines) {
    TempDir dir;
    writeText(dir / "s.txt", "# header\r\n  alpha \r\n\n\tbeta\n#gamma\ndelta");
    EXPECT_EQ(readScanList(dir / "s.txt"), (std::vector<std::string>{"alpha", "beta", "delta"}));
    writeScanList(dir / "out.txt", {"x", "y"});
    EXPECT_EQ(readFileBytes(dir / "out.txt"), "x\ny\n");
    EXPECT_EQ(readScanList(dir / "out.txt"), (std::vector<std::string>{"x", "y"}));
}

TEST(WorldDataFolder, BadScanListsNameTheFile) {
    TempDir dir;
    const auto file = dir / "s.txt";
    for (const char* text : {"a\nb\na\n", "a b\n", "a/b\n", "..\n"}) {
        writeText(file, text);
        EXPECT_EQ(dataErrorPath([&] { readScanList(file); }), file.string()) << text;
    }
    EXPECT_EQ(dataErrorPath([&] { readScanList(dir / "missing.txt"); }),
              (dir / "missing.txt").string());
    const auto out = dir / "w.txt";
    for (const std::vector<std::string>& bad :
         std::vector<std::vector<std::string>>{{"a", "a"}, {""}, {"has space"}, {"#x"}, {"a/b"}})
        EXPECT_EQ(dataErrorPath([&] { writeScanList(out, bad); }), out.string());
    EXPECT_FALSE(fs::exists(out));
}

TEST(WorldDataFolder, OpensAValidFolder) {
    TempDir dir;
    makeDataFolder(dir.path());
    EXPECT_TRUE(isDataFolder(dir.path()));
    const DataFolder folder = openDataFolder(dir.path());
    EXPECT_EQ(folder.root, dir.path());
    EXPECT_EQ(folder.scans, (std::vector<std::string>{"a", "b", "c"}));
    ASSERT_EQ(folder.splits.size(), 2u);
    EXPECT_EQ(folder.splits.at("train"), (std::vector<std::string>{"a", "b"}));
    EXPECT_EQ(folder.splits.at("test"), (std::vector<std::string>{"c"}));
    EXPECT_EQ(readConnectivity(connectivityPath(dir.path(), "b")).size(), 2u);
}

TEST(WorldDataFolder, BadFoldersNameTheProblemFile) {
    {
        TempDir dir;
        makeDataFolder(dir.path());
        fs::remove(scanListPath(dir.path()));
        EXPECT_FALSE(isDataFolder(dir.path()));
        EXPECT_EQ(dataErrorPath([&] { openDataFolder(dir.path()); }),
                  scanListPath(dir.path()).string());
    }
    {
        TempDir dir;
        makeDataFolder(dir.path());
        fs::remove(connectivityPath(dir.path(), "b"));
        EXPECT_EQ(dataErrorPath([&] { openDataFolder(dir.path()); }),
                  connectivityPath(dir.path(), "b").string());
    }
    {
        TempDir dir;
        makeDataFolder(dir.path());
        writeScanList(splitListPath(dir.path(), "val"), {"a", "zzz"});
        EXPECT_EQ(dataErrorPath([&] { openDataFolder(dir.path()); }),
                  splitListPath(dir.path(), "val").string());
    }
    {
        TempDir dir;
        EXPECT_EQ(dataErrorPath([&] { openDataFolder(dir / "nothing"); }),
                  (dir / "nothing").string());
    }
}
