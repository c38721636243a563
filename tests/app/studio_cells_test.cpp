// The studio's cells colouring in the explore mode, headless and scripted: the Wasserstein score
// of every cell of the whole cloud for a text query, per level, and its error and notice paths.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <random>
#include <regex>

#include "core/features/feature_store.h"
#include "core/field/field_io.h"
#include "core/search/proreff_planner.h"
#include "core/synthhouse/synth_encoders.h"
#include "core/viz/colormap.h"
#include "core/world/connectivity.h"
#include "core/world/data_folder.h"
#include "run_cli.h"

using namespace proreff;
using namespace proreff::test;
namespace fs = std::filesystem;

namespace {

/// One scan, two viewpoints (cameras 1.5 m above z = 0), a random-weight field and a cloud of
/// 3 m cells: cell (0, 0) holds the field's own predictions for "kettle" at r = 0.1 m, cell
/// (1, 0) those at r = 1.0 m, cells (0, 1) and (1, 1) random directions, and a few points at
/// (8, 8) too few to score.
struct CellsWorld {
    fs::path root, field;
    std::string scan = "cells0";
    size_t fine = 0, coarse = 0, unscored = 0;  ///< a point of each kind
};

CellsWorld makeCellsWorld(const fs::path& dir) {
    CellsWorld w;
    w.root = dir / "data";
    w.field = dir / "field.safetensors";
    const FieldModel field(768, 3);
    FieldFileInfo info;
    info.encoder = "synth-dino";
    saveField(w.field, field, nullptr, info);
    fs::create_directories(w.root);
    writeScanList(w.root / "scans.txt", {w.scan});
    std::vector<Viewpoint> vps(2);
    const Eigen::Vector3d at[2] = {{1.5, 1.5, 1.5}, {4.5, 4.5, 1.5}};
    for (int i = 0; i < 2; ++i) {
        vps[size_t(i)].id = "vp" + std::to_string(i);
        vps[size_t(i)].pose.block<3, 1>(0, 3) = at[i];
        vps[size_t(i)].visible = {true, true};
        vps[size_t(i)].unobstructed = {i == 1, i == 0};
    }
    writeConnectivity(connectivityPath(w.root, w.scan), vps);
    const auto encoder = createWorldEncoder("synth-dino");
    FeatureMeta meta;
    meta.encoder = "synth-dino";
    meta.dim = encoder->dim();
    meta.gridRows = encoder->gridRows();
    meta.gridCols = encoder->gridCols();
    meta.viewpoints = {"vp0", "vp1"};
    FeatureCloud cloud;
    cloud.dim = encoder->dim();
    std::mt19937 rng(4);
    std::uniform_real_distribution<float> u(0.2f, 2.8f);
    std::normal_distribution<float> g(0.f, 1.f);
    auto place = [&](float x0, float y0) {
        return Eigen::Vector3f(x0 + u(rng), y0 + u(rng), 0.5f);
    };
    const Eigen::VectorXf q = encoder->encodeText("kettle");
    for (double r : {0.1, 1.0}) {
        Eigen::MatrixXf mu;
        Eigen::VectorXf var;
        field.predict(q.data(), fibonacciSphere(600, r), mu, var);
        (r < 0.5 ? w.fine : w.coarse) = cloud.size();
        for (Eigen::Index i = 0; i < mu.cols(); ++i)
            cloud.append(place(r < 0.5 ? 0.f : 3.f, 0.f), mu.col(i).data(), 0, 0);
    }
    auto randomUnit = [&] {
        Eigen::VectorXf v(cloud.dim);
        for (int k = 0; k < cloud.dim; ++k) v[k] = g(rng);
        return Eigen::VectorXf(v.normalized());
    };
    for (float x : {0.f, 3.f})
        for (int i = 0; i < 600; ++i) cloud.append(place(x, 3.f), randomUnit().data(), 1, 0);
    w.unscored = cloud.size();
    for (int i = 0; i < 4; ++i)
        cloud.append(Eigen::Vector3f(7.5f + 0.1f * float(i), 7.5f, 0.5f), randomUnit().data(), 1,
                     0);
    FeatureCloudWriter writer(featureDir(w.root, w.scan, "synth-dino"), meta);
    writer.append(cloud);
    writer.finish();
    return w;
}

class StudioCells : public ::testing::Test {
  protected:
    void SetUp() override { world_ = makeCellsWorld(dir_.path); }

    CliResult view(const std::string& script, bool field = true) {
        const fs::path file = dir_.path / "script.txt";
        std::ofstream(file) << script;
        return runCli("view --data " + quoted(world_.root) + " --size 480x320 " +
                          (field ? "--model " + quoted(world_.field) : "") + " --script " +
                          quoted(file),
                      dir_.path);
    }

    fs::path out(const std::string& name) const { return dir_.path / name; }

    TempDir dir_{"studio_cells"};
    CellsWorld world_;
};

Eigen::Vector3f rgbAt(const cv::Mat& bgr, const Eigen::Vector2f& px) {
    const cv::Vec3b p = bgr.at<cv::Vec3b>(int(px.y()), int(px.x()));
    return Eigen::Vector3f(p[2], p[1], p[0]);
}

int changedPixels(const cv::Mat& a, const cv::Mat& b, int threshold) {
    cv::Mat diff;
    cv::absdiff(a, b, diff);
    cv::cvtColor(diff, diff, cv::COLOR_BGR2GRAY);
    return cv::countNonZero(diff > threshold);
}

TEST_F(StudioCells, EachLevelDrawsItsOwnBestCellBrightAndUnscoredCellsGrey) {
    const CliResult r =
        view("ui off\npoint-size 4\nquery kettle\nscreenshot " + out("sim.png").string() +
             "\ncolor cells\nlevel 0\nscreenshot " + out("l0.png").string() +
             "\nlevel 1\nscreenshot " + out("l1.png").string() + "\n");
    ASSERT_EQ(r.exitCode, 0) << r.err << r.out;
    std::smatch m;
    ASSERT_TRUE(std::regex_search(
        r.out, m,
        std::regex(R"(cells for "kettle" \(.*\): ([0-9]+) of ([0-9]+) cells scored, computed in)")))
        << r.out;
    EXPECT_EQ(m[1], "4") << r.out;
    EXPECT_EQ(m[2], "5") << r.out;
    EXPECT_NE(r.out.find("level 1: r = 1.0 m, Wasserstein D"), std::string::npos) << r.out;

    const cv::Mat sim = cv::imread(out("sim.png").string()),
                  l0 = cv::imread(out("l0.png").string()), l1 = cv::imread(out("l1.png").string());
    ASSERT_FALSE(l0.empty());
    ASSERT_EQ(l0.size(), l1.size());
    EXPECT_GT(changedPixels(sim, l0, 20), 2000) << "the cells colouring looks like the similarity";
    EXPECT_GT(changedPixels(l0, l1, 20), 2000) << "level 0 and level 1 drew the same";

    // Where the points of each kind land (picked in another run: a pick changes the colouring).
    const CliResult p = view("ui off\npoint-size 4\npick-point " + std::to_string(world_.fine) +
                             "\npick-point " + std::to_string(world_.coarse) + "\npick-point " +
                             std::to_string(world_.unscored) + "\n");
    ASSERT_EQ(p.exitCode, 0) << p.err;
    std::map<size_t, Eigen::Vector2f> pixel;
    static const std::regex picked(R"(picked point ([0-9]+) .* at pixel ([0-9.]+) ([0-9.]+))");
    for (auto it = std::sregex_iterator(p.out.begin(), p.out.end(), picked);
         it != std::sregex_iterator(); ++it)
        pixel[std::stoul((*it)[1])] = Eigen::Vector2f(std::stof((*it)[2]), std::stof((*it)[3]));
    ASSERT_EQ(pixel.size(), 3u) << p.out;
    std::map<std::string, Eigen::Vector2f> at{{"fine", pixel[world_.fine]},
                                              {"coarse", pixel[world_.coarse]},
                                              {"unscored", pixel[world_.unscored]}};
    const Eigen::Vector3f top = 255.f * colormap("viridis", 1.f);
    EXPECT_LT((rgbAt(l0, at["fine"]) - top).norm(), 30) << "level 0's best cell is not bright";
    EXPECT_GT((rgbAt(l0, at["coarse"]) - top).norm(), 60);
    EXPECT_LT((rgbAt(l1, at["coarse"]) - top).norm(), 30) << "level 1's best cell is not bright";
    EXPECT_GT((rgbAt(l1, at["fine"]) - top).norm(), 60);
    const Eigen::Vector3f grey = Eigen::Vector3f::Constant(0.6f * 255.f);
    EXPECT_LT((rgbAt(l0, at["unscored"]) - grey).norm(), 12) << "an unscored cell is not grey";
}

TEST_F(StudioCells, ANewQueryKeepsTheCellsColouringAndReusesTheClusters) {
    const CliResult r =
        view("color cells\nquery kettle\nquery cup\nscreenshot " + out("ui.png").string() + "\n");
    ASSERT_EQ(r.exitCode, 0) << r.err << r.out;
    EXPECT_NE(r.out.find("cells: no text query"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("cells for \"kettle\""), std::string::npos) << r.out;
    std::smatch m;
    ASSERT_TRUE(
        std::regex_search(r.out, m, std::regex(R"(cells for "cup" .*, ([0-9]+) cells clustered)")))
        << r.out;
    EXPECT_EQ(m[1], "0") << "the second query re-clustered cells";
    EXPECT_TRUE(fs::exists(out("ui.png")));
}

// A row of the cells table flies the camera to its cell (the script action the row click runs).
TEST_F(StudioCells, TheBestCellsRowFliesTheCameraThere) {
    // Where it flies is checked in-process
    // (StudioInProcess.TheBestCellsRowFliesTheCameraToItsCell); here the script line and its
    // errors.
    CliResult r = view("color cells\nquery kettle\nfly-to-cell 1\n");
    ASSERT_EQ(r.exitCode, 0) << r.err << r.out;
    EXPECT_TRUE(std::regex_search(
        r.out, std::regex(R"(flew to cell 1 at \((-?[0-9.]+), (-?[0-9.]+), (-?[0-9.]+)\))")))
        << r.out;
    r = view("color cells\nquery kettle\nfly-to-cell 9999\n");
    EXPECT_NE(r.exitCode, 0);
    EXPECT_NE(r.err.find("cells are scored at this level"), std::string::npos) << r.err;
    r = view("fly-to-cell 1\n");
    EXPECT_NE(r.exitCode, 0);
    EXPECT_NE(r.err.find("no cell scores"), std::string::npos) << r.err;
}

TEST_F(StudioCells, WithoutAFieldOrWithABadLevelTheScriptFails) {
    CliResult r = view("query kettle\ncolor cells\n", false);
    EXPECT_NE(r.exitCode, 0);
    EXPECT_NE(r.err.find("script.txt:2"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("needs a field"), std::string::npos) << r.err;
    r = view("query kettle\ncolor cells\nlevel 2\n");
    EXPECT_NE(r.exitCode, 0);
    EXPECT_NE(r.err.find("script.txt:3"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("0..1 (r = 0.1 m, r = 1.0 m)"), std::string::npos) << r.err;
    r = view("level one\n");
    EXPECT_NE(r.exitCode, 0);
    EXPECT_NE(r.err.find("not an integer"), std::string::npos) << r.err;
}

}  // namespace
