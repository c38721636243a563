// The PCD / PLY export (core/pcl/cloud_file.h) read back with PCL's own io, and `proreff
// export-cloud` and the studio's export-cloud action on the tiny world.
#include <gtest/gtest.h>
#include <pcl/PCLPointCloud2.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>

#include <cmath>
#include <cstring>
#include <fstream>

#include "../app/run_cli.h"
#include "core/errors.h"
#include "core/pcl/cloud_file.h"

using namespace proreff;
using namespace proreff::test;
namespace fs = std::filesystem;

namespace {

pcl::PCLPointCloud2 readBack(const fs::path& file) {
    pcl::PCLPointCloud2 c;
    const int rc = file.extension() == ".pcd" ? pcl::io::loadPCDFile(file.string(), c)
                                              : pcl::io::loadPLYFile(file.string(), c);
    EXPECT_EQ(rc, 0) << file;
    return c;
}

/// Field `name` of point i as a float (NaN when absent, so a missing field counts as no value).
float value(const pcl::PCLPointCloud2& c, const std::string& name, size_t i) {
    for (const pcl::PCLPointField& f : c.fields)
        if (f.name == name) {
            float v;
            std::memcpy(&v, c.data.data() + i * c.point_step + f.offset, 4);
            return v;
        }
    return NAN;
}

bool hasField(const pcl::PCLPointCloud2& c, const std::string& name) {
    for (const pcl::PCLPointField& f : c.fields)
        if (f.name == name) return true;
    return false;
}

CloudExport sample() {
    CloudExport c;
    c.positions = {{0.f, 1.f, 2.f}, {-3.5f, 4.25f, 0.5f}, {10.f, -1.f, 2.5f}};
    c.colors = {{255, 0, 0}, {0, 128, 255}, {7, 8, 9}};
    c.scalars = {{"similarity", {0.1f, 0.9f, NAN}}, {"cell_d_r0_1", {1.5f, 2.f, 0.25f}}};
    return c;
}

}  // namespace

TEST(CloudFile, PcdAndPlyHoldPositionsColoursAndEveryScalar) {
    TempDir dir("cloud_file");
    for (const char* name : {"c.pcd", "c.ply"}) {
        for (bool ascii : {false, true}) {
            const fs::path file = dir.path / name;
            writeCloudFile(file, sample(), ascii);
            const pcl::PCLPointCloud2 c = readBack(file);
            ASSERT_EQ(c.width * c.height, 3u) << name;
            const CloudExport s = sample();
            for (size_t i = 0; i < 3; ++i) {
                EXPECT_FLOAT_EQ(value(c, "x", i), s.positions[i][0]) << name << i;
                EXPECT_FLOAT_EQ(value(c, "y", i), s.positions[i][1]) << name << i;
                EXPECT_FLOAT_EQ(value(c, "z", i), s.positions[i][2]) << name << i;
                EXPECT_FLOAT_EQ(value(c, "cell_d_r0_1", i), s.scalars[1].values[i]) << name;
            }
            EXPECT_FLOAT_EQ(value(c, "similarity", 1), 0.9f) << name;
            EXPECT_TRUE(std::isnan(value(c, "similarity", 2))) << name << " keeps NaN";
            // PCL reads the colour back as its packed rgb (PLY: from red, green, blue).
            ASSERT_TRUE(hasField(c, "rgb") || hasField(c, "rgba")) << name;
            for (const pcl::PCLPointField& f : c.fields)
                if (f.name == "rgb" || f.name == "rgba") {
                    uint32_t packed;
                    std::memcpy(&packed, c.data.data() + c.point_step + f.offset, 4);
                    EXPECT_EQ((packed >> 16) & 0xff, 0u) << name;
                    EXPECT_EQ((packed >> 8) & 0xff, 128u) << name;
                    EXPECT_EQ(packed & 0xff, 255u) << name;
                }
            EXPECT_FALSE(fs::exists(dir.path / ("." + std::string(name) + ".partial" +
                                                fs::path(name).extension().string())));
        }
    }
}

TEST(CloudFile, BadInputIsRefusedAndNothingIsWritten) {
    TempDir dir("cloud_file_bad");
    EXPECT_THROW(writeCloudFile(dir.path / "c.xyz", sample()), UsageError);
    CloudExport c = sample();
    c.scalars[0].values.pop_back();
    EXPECT_THROW(writeCloudFile(dir.path / "c.pcd", c), UsageError);
    c = sample();
    c.scalars[1].name = "x";
    EXPECT_THROW(writeCloudFile(dir.path / "c.pcd", c), UsageError);
    c = sample();
    c.scalars[1].name = "similarity";
    EXPECT_THROW(writeCloudFile(dir.path / "c.pcd", c), UsageError);
    c = sample();
    c.colors.pop_back();
    EXPECT_THROW(writeCloudFile(dir.path / "c.ply", c), UsageError);
    EXPECT_TRUE(fs::is_empty(dir.path));
    EXPECT_THROW(writeCloudFile(dir.path / "missing" / "c.pcd", sample()), DataError);
}

class ExportCloudCli : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        dir_ = new TempDir("export_cloud");
        makeTinyWorld(dir_->path / "data", dir_->path, "--encoder synth-dino");
        if (HasFatalFailure()) return;
        writeRandomField(dir_->path / "field.safetensors");
    }
    static void TearDownTestSuite() { delete dir_; }
    static fs::path data() { return dir_->path / "data"; }
    static TempDir* dir_;
};

TempDir* ExportCloudCli::dir_ = nullptr;

TEST_F(ExportCloudCli, AScanWithItsQueryAndCellScoresReadsBackInPcl) {
    const fs::path out = dir_->path / "scan.ply";
    CliResult r = runCli("export-cloud --data " + quoted(data()) + " --query bed --model " +
                             quoted(dir_->path / "field.safetensors") +
                             " --allow-foreign-field --out " + quoted(out),
                         dir_->path);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.err.find("WARNING"), std::string::npos) << r.err;
    const pcl::PCLPointCloud2 c = readBack(out);
    ASSERT_GT(c.width, 100u);
    for (const char* f :
         {"x", "rgb", "height", "floor", "similarity", "cell_d_r0_1", "cell_d_r1_0"})
        EXPECT_TRUE(hasField(c, f)) << f << " in " << r.out;
    float best = -2;
    size_t finiteD = 0;
    for (size_t i = 0; i < c.width; ++i) {
        best = std::max(best, value(c, "similarity", i));
        EXPECT_FLOAT_EQ(value(c, "height", i), value(c, "z", i));
        finiteD += std::isfinite(value(c, "cell_d_r1_0", i));
    }
    EXPECT_GT(best, 0.5f) << "the bed's points are in the file";
    EXPECT_GT(finiteD, 0u) << "some cells are scored";

    // A pick gives the field's prediction around it; a field of another world is refused.
    const fs::path pcd = dir_->path / "pick.pcd";
    r = runCli("export-cloud --data " + quoted(data()) + " --pick 5 --model " +
                   quoted(dir_->path / "field.safetensors") + " --out " + quoted(pcd),
               dir_->path);
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("does not fit"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(pcd));
    r = runCli("export-cloud --data " + quoted(data()) + " --pick 5 --model " +
                   quoted(dir_->path / "field.safetensors") + " --allow-foreign-field --out " +
                   quoted(pcd),
               dir_->path);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const pcl::PCLPointCloud2 picked = readBack(pcd);
    EXPECT_TRUE(hasField(picked, "prediction_base")) << r.out;  // a field without alignment
    size_t predicted = 0;
    for (size_t i = 0; i < picked.width; ++i)
        predicted += std::isfinite(value(picked, "prediction_base", i));
    EXPECT_GT(predicted, 0u) << "points within --radius of the pick have a prediction";
    EXPECT_LT(predicted, picked.width) << "points beyond it have none";

    // Bad input: an output over an input, a bad extension, a pick past the cloud.
    r = runCli("export-cloud --data " + quoted(data()) + " --model " +
                   quoted(dir_->path / "field.safetensors") + " --out " +
                   quoted(dir_->path / "field.safetensors"),
               dir_->path);
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("would overwrite"), std::string::npos) << r.err;
    r = runCli("export-cloud --data " + quoted(data()) + " --out " + quoted(dir_->path / "a.txt"),
               dir_->path);
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find(".pcd or .ply"), std::string::npos) << r.err;
    r = runCli("export-cloud --data " + quoted(data()) + " --pick 99999999 --out " +
                   quoted(dir_->path / "b.pcd"),
               dir_->path);
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("--pick 99999999"), std::string::npos) << r.err;
}

TEST_F(ExportCloudCli, TheStudioExportsWhatItShows) {
    const fs::path all = dir_->path / "all.pcd", floor0 = dir_->path / "floor0.pcd";
    const fs::path script = dir_->path / "export.txt";
    std::ofstream(script) << "query bed\nexport-cloud " << all.string()
                          << "\nfloor 0\nexport-cloud " << floor0.string() << "\n";
    const CliResult r = runCli("view --data " + quoted(data()) + " --model " +
                                   quoted(dir_->path / "field.safetensors") +
                                   " --size 320x240 --script " + quoted(script),
                               dir_->path);
    ASSERT_EQ(r.exitCode, 0) << r.err << r.out;
    // The studio opens a field of another world, but says so loudly.
    EXPECT_NE(
        r.err.find("WARNING: " + (dir_->path / "field.safetensors").string() + " does not fit"),
        std::string::npos)
        << r.err;
    EXPECT_NE(r.out.find("exported"), std::string::npos) << r.out;
    const pcl::PCLPointCloud2 a = readBack(all), b = readBack(floor0);
    EXPECT_TRUE(hasField(a, "similarity"));
    EXPECT_TRUE(hasField(a, "rgb"));
    EXPECT_GT(a.width, 0u);
    EXPECT_LE(b.width, a.width) << "the floor filter applies to the export";
    for (size_t i = 0; i < b.width; ++i) EXPECT_EQ(value(b, "floor", i), 0.f);
}
