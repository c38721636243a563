// The explore mode's cells colouring in-process, on the cells world (tests/app/cells_world.h):
// each level draws its own best cell bright and unscored cells grey, and a new query keeps the
// colouring and re-scores without clustering the cells again.
#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "app/studio/explore_mode.h"
#include "app/studio/scene_actions.h"
#include "app/studio/studio.h"
#include "app/studio/studio_script.h"
#include "cells_world.h"
#include "core/viz/colormap.h"
#include "run_cli.h"

using namespace proreff;
using namespace proreff::app;
using namespace proreff::test;
namespace fs = std::filesystem;

namespace {

class CellsInProcess : public ::testing::Test {
  protected:
    void SetUp() override { world_ = makeCellsWorld(dir_.path); }
    Studio& open() {
        StudioOptions o;
        o.data = world_.root;
        o.model = world_.field;
        o.width = 480;
        o.height = 320;
        studio_ = std::make_unique<Studio>(o, true);
        studio_->settle();
        return *studio_;
    }
    void run(const std::string& line) { runScriptLine(*studio_, line); }

    TempDir dir_{"cells_inprocess"};
    CellsWorld world_;
    std::unique_ptr<Studio> studio_;
};

Eigen::Vector3f rgbAt(const cv::Mat& rgb, const Eigen::Vector2f& px) {
    const cv::Vec3b p = rgb.at<cv::Vec3b>(int(px.y()), int(px.x()));
    return Eigen::Vector3f(p[0], p[1], p[2]);
}

int changedPixels(const cv::Mat& a, const cv::Mat& b, int threshold) {
    cv::Mat diff;
    cv::absdiff(a, b, diff);
    cv::cvtColor(diff, diff, cv::COLOR_RGB2GRAY);
    return cv::countNonZero(diff > threshold);
}

TEST_F(CellsInProcess, EachLevelDrawsItsOwnBestCellBrightAndUnscoredCellsGrey) {
    Studio& s = open();
    run("ui off");
    run("point-size 4");
    // Where the points of each kind land (the camera stays as the open framed it).
    std::map<std::string, Eigen::Vector2f> at;
    for (const auto& [name, i] : {std::pair<std::string, size_t>{"fine", world_.fine},
                                  {"coarse", world_.coarse},
                                  {"unscored", world_.unscored}}) {
        const auto px = pointPixel(s, i);
        ASSERT_TRUE(px) << name << " is off screen";
        at[name] = *px;
    }
    run("query kettle");
    const cv::Mat sim = s.render();
    run("color cells");
    run("level 0");
    const CellLevelScores* scores = s.explore().cells().scores();
    ASSERT_NE(scores, nullptr);
    EXPECT_EQ(scores->scored, 4);
    EXPECT_EQ(scores->cells.size(), 5u);
    const cv::Mat l0 = s.render();
    run("level 1");
    EXPECT_NE(s.state().message.find("level 1: r = 1.0 m, Wasserstein D"), std::string::npos)
        << s.state().message;
    const cv::Mat l1 = s.render();
    EXPECT_GT(changedPixels(sim, l0, 20), 2000) << "the cells colouring looks like the similarity";
    EXPECT_GT(changedPixels(l0, l1, 20), 2000) << "level 0 and level 1 drew the same";
    const Eigen::Vector3f top = 255.f * colormap("viridis", 1.f);
    EXPECT_LT((rgbAt(l0, at["fine"]) - top).norm(), 30) << "level 0's best cell is not bright";
    EXPECT_GT((rgbAt(l0, at["coarse"]) - top).norm(), 60);
    EXPECT_LT((rgbAt(l1, at["coarse"]) - top).norm(), 30) << "level 1's best cell is not bright";
    EXPECT_GT((rgbAt(l1, at["fine"]) - top).norm(), 60);
    const Eigen::Vector3f grey = Eigen::Vector3f::Constant(0.6f * 255.f);
    EXPECT_LT((rgbAt(l0, at["unscored"]) - grey).norm(), 12) << "an unscored cell is not grey";
}

TEST_F(CellsInProcess, ANewQueryKeepsTheCellsColouringAndReusesTheClusters) {
    Studio& s = open();
    run("color cells");
    EXPECT_EQ(s.explore().cells().scores(), nullptr);
    EXPECT_NE(s.state().message.find("cells: no text query"), std::string::npos)
        << s.state().message;
    run("query kettle");
    EXPECT_EQ(s.state().color, "cells");
    const CellLevelScores* kettle = s.explore().cells().scores();
    ASSERT_NE(kettle, nullptr);
    EXPECT_GT(kettle->reclustered, 0);  // the first scoring clusters the cells
    const std::vector<float> kettleD = kettle->points[0];
    run("query cup");
    EXPECT_EQ(s.state().color, "cells");
    const CellLevelScores* cup = s.explore().cells().scores();
    ASSERT_NE(cup, nullptr);
    EXPECT_EQ(cup->reclustered, 0) << "the second query re-clustered cells";
    EXPECT_NE(cup->points[0], kettleD) << "the cells were not scored for the new query";
    EXPECT_NE(s.state().message.find("cells for \"cup\""), std::string::npos) << s.state().message;
}

}  // namespace
