// The studio as a library, driven in-process on the hand-made world (tests/app/studio_world.h):
// its state after each action and the pixels it renders (headless through OSMesa). The
// end-to-end tests through `proreff view --script` are in tests/app/studio_test.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <opencv2/core.hpp>

#include "app/studio/studio.h"
#include "app/studio/studio_script.h"
#include "core/errors.h"
#include "core/features/similarity.h"
#include "core/synthhouse/synth_encoders.h"
#include "core/viz/colormap.h"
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
    ASSERT_TRUE(s.pointPixel(world_.marker).has_value());
    const cv::Mat px = s.render();
    ASSERT_EQ(px.cols, 480);
    ASSERT_EQ(px.rows, 320);
    ASSERT_EQ(px.type(), CV_8UC3);
}

TEST_F(StudioInProcess, AQueryColoursTheKettleInTheTopColour) {
    Studio& s = open();
    run("ui off");
    run("range 0 0.5");
    run("query kettle");
    EXPECT_EQ(s.state().queryText, "kettle");
    // The shown scalars are core similarity's, and their best point is a kettle point.
    const StoredFeatureCloud cloud(featureDir(world_.root, world_.scan, "synth-dino"));
    const auto expect = cosineToQueryHalf(cloud.embeddings().data(), cloud.size(),
                                          createWorldEncoder("synth-dino")->encodeText("kettle"));
    ASSERT_EQ(s.scalars(0).size(), expect.size());
    for (size_t i = 0; i < expect.size(); i += 97) EXPECT_FLOAT_EQ(s.scalars(0)[i], expect[i]);
    const size_t best = size_t(std::max_element(expect.begin(), expect.end()) - expect.begin());
    ASSERT_GE(best, world_.kettleBegin);
    ASSERT_LT(best, world_.kettleEnd);

    const auto at = s.pointPixel(best);
    ASSERT_TRUE(at.has_value());
    const cv::Mat px = s.render();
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

}  // namespace
