// The studio as a library, driven in-process on the hand-made world (tests/app/studio_world.h):
// its state after each action and the pixels it renders (headless through OSMesa). The
// end-to-end tests through `proreff view --script` are in tests/app/studio_test.cpp.
#include <fmt/core.h>
#include <gtest/gtest.h>

#include <csignal>

#include <sys/stat.h>

#include <algorithm>
#include <fstream>
#include <numeric>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "app/studio/explore_mode.h"
#include "app/studio/scene_actions.h"
#include "app/studio/studio.h"
#include "app/studio/studio_mode.h"
#include "app/studio/studio_script.h"
#include "core/errors.h"
#include "core/features/similarity.h"
#include "core/synthhouse/synth_encoders.h"
#include "core/viz/colormap.h"
#include "run_cli.h"
#include "studio_world.h"

using namespace proreff;
using namespace proreff::app;
using namespace proreff::test;
namespace fs = std::filesystem;

namespace {

class StudioInProcess : public ::testing::Test {
  protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() /
               ("proreff_studio_lib_" +
                std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
        fs::remove_all(dir_);
        world_ = makeStudioWorld(dir_ / "data");
    }
    void TearDown() override {
        studio_.reset();
        fs::remove_all(dir_);
    }

    Studio& open(const std::string& extraModel = "") {
        StudioOptions o;
        o.data = world_.root;
        o.width = 480;
        o.height = 320;
        if (!extraModel.empty()) o.model = extraModel;
        studio_ = std::make_unique<Studio>(o, /*headless=*/true);
        studio_->settle();  // the building loads off the UI thread
        return *studio_;
    }
    void run(const std::string& line) { runScriptLine(*studio_, line); }

    fs::path dir_;
    StudioWorld world_;
    std::unique_ptr<Studio> studio_;
};

double colorDistance(const cv::Vec3b& a, const Eigen::Vector3f& b) {
    return (Eigen::Vector3f(a[0], a[1], a[2]) - 255.f * b).norm();
}

TEST_F(StudioInProcess, OpensTheWorldAndFramesIt) {
    Studio& s = open();
    EXPECT_TRUE(s.hasData());
    EXPECT_EQ(s.data().scan, world_.scan);
    EXPECT_EQ(s.data().positions.size(), world_.points);
    EXPECT_EQ(std::string(s.mode().name()), "explore");
    // Frame-all puts the marker (a corner of the world) inside the view.
    ASSERT_TRUE(pointPixel(s, world_.marker).has_value());
    const cv::Mat px = s.render();
    ASSERT_EQ(px.cols, 480);
    ASSERT_EQ(px.rows, 320);
    ASSERT_EQ(px.type(), CV_8UC3);
}

TEST_F(StudioInProcess, AQueryColoursTheKettleInTheTopColour) {
    Studio& s = open();
    run("ui off");
    EXPECT_THROW(run("range 0 0.5"), DataError);  // pca shows colours: no range
    const cv::Mat pca = s.render();
    run("query kettle");
    const std::string notice = s.state().message;
    run("range 0 0.5");
    EXPECT_EQ(s.state().queryText, "kettle");
    EXPECT_EQ(s.state().color, "similarity");
    EXPECT_EQ(s.explore().similarity().values().fit(), RangeFit::Manual);
    EXPECT_FLOAT_EQ(s.explore().similarity().values().range().hi, 0.5f);
    // The shown scalars are core similarity's, and their best point is a kettle point.
    const StoredFeatureCloud cloud(featureDir(world_.root, world_.scan, "synth-dino"));
    const auto expect = cosineToQueryHalf(cloud.embeddings().data(), cloud.size(),
                                          createWorldEncoder("synth-dino")->encodeText("kettle"));
    ASSERT_EQ(s.explore().similarity().values().scalars().size(), expect.size());
    for (size_t i = 0; i < expect.size(); i += 97)
        EXPECT_FLOAT_EQ(s.explore().similarity().values().scalars()[i], expect[i]);
    const size_t best = size_t(std::max_element(expect.begin(), expect.end()) - expect.begin());
    ASSERT_GE(best, world_.kettleBegin);
    ASSERT_LT(best, world_.kettleEnd);
    EXPECT_NE(notice.find(fmt::format("query kettle: max similarity {:.4f} at point {} ",
                                      expect[best], best)),
              std::string::npos)
        << notice;

    const auto at = pointPixel(s, best);
    ASSERT_TRUE(at.has_value());
    const cv::Mat px = s.render();
    cv::Mat diff;
    cv::absdiff(pca, px, diff);
    cv::cvtColor(diff, diff, cv::COLOR_RGB2GRAY);
    EXPECT_GT(cv::countNonZero(diff > 20), 2000) << "the heatmap did not change the image";
    const Eigen::Vector3f top = colormap("viridis", 1.f);
    int bright = 0, far = 0;
    for (int y = 0; y < px.rows; ++y)
        for (int x = 0; x < px.cols; ++x) {
            if (colorDistance(px.at<cv::Vec3b>(y, x), top) > 30) continue;
            ++bright;
            far += (Eigen::Vector2f(float(x), float(y)) - *at).norm() > 30.f;
        }
    EXPECT_GT(bright, 20);
    EXPECT_EQ(far, 0) << "top-colour pixels away from the kettle";
}

TEST_F(StudioInProcess, TheCeilingCutHidesWhatIsAboveIt) {
    Studio& s = open();
    run("cut on 0.5");
    size_t expect = 0;
    for (const auto& p : s.data().positions) expect += p.z() <= 0.5f;
    ASSERT_EQ(s.visibility().size(), world_.points);
    EXPECT_EQ(size_t(std::count(s.visibility().begin(), s.visibility().end(), uint8_t(1))), expect);
    EXPECT_EQ(s.visibility()[world_.marker], 0);  // 1.2 m up
    run("cut off");
    EXPECT_TRUE(s.visibility().empty() || std::count(s.visibility().begin(), s.visibility().end(),
                                                     uint8_t(1)) == long(world_.points));
}

TEST_F(StudioInProcess, ABadActionThrowsAndLeavesTheStateAlone) {
    Studio& s = open();
    run("query kettle");
    EXPECT_THROW(run("range 0.5 0.1"), DataError);
    EXPECT_THROW(run("frobnicate"), DataError);
    EXPECT_THROW(run("floor 3"), DataError);
    EXPECT_EQ(s.state().queryText, "kettle");
    EXPECT_EQ(s.state().floor, -1);
}

TEST_F(StudioInProcess, EachQuantityKeepsItsOwnMapAndRange) {
    Studio& s = open();
    run("query kettle");
    run("range 0.1 0.4");
    run("colormap magma");
    run("color height");
    EXPECT_EQ(s.state().color, "height");
    // Height fits its own range to the shown points; similarity kept what it was given.
    const PointQuantity& height = s.explore().height().values();
    EXPECT_EQ(height.fit(), RangeFit::Auto);
    EXPECT_EQ(height.colormap(), "viridis");
    float top = -1;
    for (size_t i = 0; i < world_.points; ++i)
        if (s.visibility()[i]) top = std::max(top, s.data().positions[i].z());
    EXPECT_FLOAT_EQ(height.range().hi, top);
    run("cut on 0.5");  // the fit follows the shown points
    s.coloring()->shownQuantities(s);
    EXPECT_LE(height.range().hi, 0.5f);
    const auto& h = height.histogram();
    EXPECT_EQ(std::accumulate(h.begin(), h.end(), 0u),
              uint32_t(std::count(s.visibility().begin(), s.visibility().end(), uint8_t(1))));
    run("color similarity");
    const PointQuantity& sim = s.explore().similarity().values();
    EXPECT_EQ(sim.colormap(), "magma");
    EXPECT_FLOAT_EQ(sim.range().lo, 0.1f);
    EXPECT_FLOAT_EQ(sim.range().hi, 0.4f);
    run("range percentile 5 95");
    EXPECT_EQ(sim.fit(), RangeFit::Percentile);
    EXPECT_LT(sim.range().lo, sim.range().hi);
    run("range auto");
    EXPECT_EQ(sim.fit(), RangeFit::Auto);
    EXPECT_THROW(run("range percentile 95 5"), DataError);
    EXPECT_THROW(run("range wide"), DataError);
}

TEST_F(StudioInProcess, TheColourPanelDrawsTheHistogram) {
    Studio& s = open();
    run("query kettle");
    run("range auto");
    const cv::Mat with = s.render();
    // The panel's histogram sits in the Colour window of the left column: with every bin empty
    // (a range far from the values) its bars vanish.
    run("range 5 6");
    const auto& h = s.explore().similarity().values().histogram();
    EXPECT_EQ(h.front() + h.back(), uint32_t(world_.points));  // every value in an end bin
    const cv::Mat without = s.render();
    cv::Mat diff;
    cv::absdiff(with(cv::Rect(0, 0, 316, 320)), without(cv::Rect(0, 0, 316, 320)), diff);
    EXPECT_GT(cv::countNonZero(diff.reshape(1) > 40), 50) << "the histogram did not change";
}

TEST_F(StudioInProcess, ColouringsBelongToTheMode) {
    Studio& s = open();
    std::vector<std::string> names;
    for (const Coloring* c : s.mode().colorings()) names.push_back(c->name());
    EXPECT_EQ(names, (std::vector<std::string>{"rgb", "pca", "height", "similarity", "prediction",
                                               "cells"}));
    try {
        run("color prediction");  // no field loaded
        ADD_FAILURE() << "prediction without a field";
    } catch (const DataError& e) {
        EXPECT_NE(std::string(e.what()).find("needs a field"), std::string::npos) << e.what();
    }
    // Without colour images the rgb colouring says so and shows the PCA colours (both are
    // computed off the UI thread; the script line settles).
    run("color rgb");
    EXPECT_EQ(s.state().color, "pca");
    EXPECT_NE(s.state().message.find("showing PCA"), std::string::npos) << s.state().message;
    EXPECT_TRUE(s.explore().pca().values().isColor());
    EXPECT_EQ(s.explore().pca().values().colors().size(), world_.points);
    run("mode agents");
    EXPECT_EQ(std::string(s.mode().name()), "agents");
    EXPECT_EQ(s.mode().colorings().size(), 2u);
    try {
        run("color rgb");
        ADD_FAILURE() << "the agents mode took rgb";
    } catch (const DataError& e) {
        EXPECT_NE(std::string(e.what()).find("similarity, cells"), std::string::npos) << e.what();
    }
    // A mode without the shown colouring's name shows its first; the name stays for the next.
    EXPECT_EQ(std::string(s.coloring()->name()), "similarity");
    run("key 1");  // the mode's first colouring
    EXPECT_EQ(s.state().color, "similarity");
    run("mode explore");
    EXPECT_EQ(std::string(s.coloring()->name()), "similarity");
    run("key 3");
    EXPECT_EQ(s.state().color, "height");
    // The human mode's actions need --human.
    try {
        run("give-up");
        ADD_FAILURE() << "give-up ran without the human mode";
    } catch (const DataError& e) {
        EXPECT_NE(std::string(e.what()).find("human mode"), std::string::npos) << e.what();
    }
    EXPECT_EQ(std::string(s.mode().name()), "explore");
}

TEST_F(StudioInProcess, EveryFieldHasItsOwnPredictionRange) {
    const fs::path a = dir_ / "a.safetensors", b = dir_ / "b.safetensors";
    writeRandomField(a, 1);
    writeRandomField(b, 2);
    StudioOptions o;
    o.data = world_.root;
    o.width = 480;
    o.height = 320;
    o.model = a;
    o.base = b;
    studio_ = std::make_unique<Studio>(o, true);
    Studio& s = *studio_;
    s.settle();
    run("pick-point " + std::to_string(world_.kettleBegin));
    EXPECT_EQ(s.state().color, "prediction");
    ASSERT_EQ(s.viewports().size(), 2u);
    ASSERT_NE(s.explore().prediction().values(1), nullptr);
    const PointQuantity& p0 = *s.explore().prediction().values(0);
    const PointQuantity& p1 = *s.explore().prediction().values(1);
    s.coloring()->shownQuantities(s);
    EXPECT_EQ(p0.fit(), RangeFit::Percentile);
    EXPECT_NE(p0.range().lo, p1.range().lo);  // two fields, two ranges
    // The title says each field's own range.
    const std::string title = s.mode().viewportTitle(s, 1);
    EXPECT_NE(title.find(fmt::format("colours {:.2f} to {:.2f}", p1.range().lo, p1.range().hi)),
              std::string::npos)
        << title;
    run("range 0 1");  // a manual range: every view of the colouring
    EXPECT_FLOAT_EQ(p0.range().hi, 1.f);
    EXPECT_FLOAT_EQ(p1.range().hi, 1.f);
    // Each field's figures, and the two views draw differently.
    const auto& stats = s.explore().prediction().stats();
    ASSERT_EQ(stats.size(), 2u);
    EXPECT_GT(stats[0].points, 0u);
    EXPECT_EQ(stats[0].points, stats[1].points);  // the same points within the radius
    EXPECT_NE(stats[0].mean, stats[1].mean);
    run("ui off");
    const cv::Mat img = s.render();
    const auto vps = s.viewports();
    ASSERT_EQ(vps.size(), 2u);
    const int w = std::min(vps[0].width, vps[1].width);
    const cv::Mat left = img(cv::Rect(vps[0].x, 0, w, img.rows)),
                  right = img(cv::Rect(vps[1].x, 0, w, img.rows));
    cv::Mat diff;
    cv::absdiff(left, right, diff);
    EXPECT_GT(cv::countNonZero(diff.reshape(1) > 10), 100) << "two fields drew the same";
}

// The predictions run off the UI thread; a slider drag (several radii before the first result)
// coalesces: the last radius is the one shown, and the ones between are never computed.
TEST_F(StudioInProcess, ARadiusDragComputesTheLastValue) {
    const fs::path a = dir_ / "drag.safetensors";
    writeRandomField(a, 1);
    Studio& s = open(a.string());
    run("pick-point " + std::to_string(world_.kettleBegin));
    const PredictionColoring& p = s.explore().prediction();
    EXPECT_FLOAT_EQ(p.shownRadius(), 3.f);  // the default radius
    const int before = p.started();
    run("radius 1 1.5 2.5 3.5");  // one line: four radii, then it settles
    EXPECT_FLOAT_EQ(p.shownRadius(), 3.5f);
    EXPECT_LE(p.started() - before, 2) << "the radii between were computed";
    EXPECT_NE(s.state().message.find("within 3.5 m"), std::string::npos) << s.state().message;
}

// A pick at the pixel where a point lands picks that point; the panels' column and empty space
// pick nothing, and say so.
TEST_F(StudioInProcess, PickingTheProjectedPointReturnsIt) {
    Studio& s = open();
    s.render();  // the layout of the frame a click would land in
    const auto px = pointPixel(s, world_.marker);
    ASSERT_TRUE(px);
    EXPECT_TRUE(s.explore().pickPixel(s, px->x(), px->y()));
    ASSERT_TRUE(s.state().pick);
    EXPECT_EQ(s.state().pick->index, world_.marker);
    EXPECT_EQ(s.state().color, "similarity");
    EXPECT_FALSE(s.explore().pickPixel(s, 2, 2));  // the panels' column
    EXPECT_NE(s.state().message.find("pick 2 2: no view there"), std::string::npos)
        << s.state().message;
    EXPECT_EQ(s.state().pick->index, world_.marker);  // a miss keeps the pick
    run("ui off");
    EXPECT_FALSE(s.explore().pickPixel(s, 2, 2));
    EXPECT_NE(s.state().message.find("pick 2 2: no point there"), std::string::npos)
        << s.state().message;
    run("clear-pick");
    EXPECT_FALSE(s.state().pick);
}

// A row of the best cells' table flies the camera to that cell: rank 1 is the cell of lowest D
// at the shown level.
TEST_F(StudioInProcess, TheBestCellsRowFliesTheCameraToItsCell) {
    const fs::path a = dir_ / "a.safetensors";
    writeRandomField(a, 1);
    Studio& s = open(a.string());
    run("color cells");
    run("query kettle");
    const CellLevelScores* scores = s.explore().cells().scores();
    ASSERT_NE(scores, nullptr);
    for (int level = 0; level < int(scores->radii.size()); ++level) {
        run("level " + std::to_string(level));
        const CellScore* lowest = nullptr;
        for (const CellScore& c : scores->cells)
            if (c.score.size() > size_t(level) && std::isfinite(c.score[size_t(level)]) &&
                (!lowest || c.score[size_t(level)] < lowest->score[size_t(level)]))
                lowest = &c;
        ASSERT_NE(lowest, nullptr) << level;
        run("fly-to-cell 1");
        EXPECT_LT((s.state().camera.target - lowest->center).norm(), 1e-5f) << level;
    }
}

// The building loads off the UI thread: with the cloud's meta.json a named pipe, the loader
// blocks on it until the test writes, and meanwhile the studio draws frames and says what runs.
TEST_F(StudioInProcess, TheViewKeepsDrawingWhileABuildingLoads) {
    const fs::path meta = featureDir(world_.root, world_.scan, "synth-dino") / "meta.json";
    fs::remove(meta);
    ASSERT_EQ(::mkfifo(meta.c_str(), 0600), 0);
    StudioOptions o;
    o.data = world_.root;
    o.width = 320;
    o.height = 200;
    studio_ = std::make_unique<Studio>(o, true);  // returns while the loader waits on the pipe
    Studio& s = *studio_;
    EXPECT_FALSE(s.hasData());
    for (int i = 0; i < 3; ++i) s.frame();
    EXPECT_EQ(s.frameStats().frames, 3u);
    EXPECT_NE(s.busyWith().find("loading scan " + world_.scan), std::string::npos) << s.busyWith();
    // Unblocks the reader: not a cloud's meta.json. The reader may close its end before the
    // write lands (it sizes the file first): then the write fails instead of raising SIGPIPE,
    // and the reader has read nothing, which is no cloud's meta.json either.
    std::signal(SIGPIPE, SIG_IGN);
    { std::ofstream(meta) << "{"; }
    try {
        s.settle();
        ADD_FAILURE() << "a broken meta.json loaded";
    } catch (const DataError& e) {
        EXPECT_NE(std::string(e.what()).find("meta.json"), std::string::npos) << e.what();
    }
    EXPECT_FALSE(s.hasData());  // the studio kept what it had
    EXPECT_EQ(s.busyWith(), "");
}

// The export is written off the UI thread; its notice (or its error) comes when it is done.
TEST_F(StudioInProcess, TheCloudExportIsWrittenInTheBackground) {
    Studio& s = open();
    run("query kettle");
    s.explore().exportCloud(
        s, dir_ / "kettle.ply");  // not the script line: it would wait for the export
    EXPECT_NE(s.busyWith().find("exporting"), std::string::npos)
        << "the export returned with no job in the background: " << s.busyWith();
    s.settle();
    EXPECT_TRUE(fs::exists(dir_ / "kettle.ply"));
    EXPECT_NE(s.state().message.find("exported " + std::to_string(world_.points) + " points"),
              std::string::npos)
        << s.state().message;
    EXPECT_NE(s.state().message.find("similarity"), std::string::npos) << s.state().message;
    EXPECT_EQ(s.busyWith(), "");
    const fs::path nowhere = dir_ / "no" / "such" / "folder" / "x.pcd";
    try {
        run("export-cloud " + nowhere.string());
        ADD_FAILURE() << "an export into a missing folder succeeded";
    } catch (const DataError& e) {
        EXPECT_NE(std::string(e.what()).find("x.pcd"), std::string::npos) << e.what();
    }
}

}  // namespace
