#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <vector>

#include "core/geometry/camera.h"
#include "core/matterport/camera_conf.h"
#include "matterport_test_util.h"

using namespace proreff;
using proreff::testing::expectDataError;
using proreff::testing::TempDir;

namespace {

const char* kIdentity = "1 0 0 0  0 1 0 0  0 0 1 0  0 0 0 1";

std::vector<std::string> sampleLines() {
    return {
        "dataset matterport",
        "n_images 3",
        "depth_directory undistorted_depth_images",
        "color_directory undistorted_color_images",
        "",
        "intrinsics_matrix 1076.45 0 629.163  0 1075.99 522.276  0 0 1",
        "scan aa11_d0_0.png aa11_i0_0.jpg 0 0 1 2.5  1 0 0 -1.25  0 1 0 1.5  0 0 0 1",
        "scan aa11_d0_1.png aa11_i0_1.jpg " + std::string(kIdentity),
        "intrinsics_matrix 1000 0 640  0 1001 512  0 0 1",
        "scan bb22_d1_5.png bb22_i1_5.jpg " + std::string(kIdentity),
    };
}

std::string join(const std::vector<std::string>& lines) {
    std::string s;
    for (const auto& l : lines) s += l + "\n";
    return s;
}

std::string withLine(size_t index, const std::string& replacement) {
    auto lines = sampleLines();
    if (replacement.empty())
        lines.erase(lines.begin() + static_cast<long>(index));
    else
        lines[index] = replacement;
    return join(lines);
}

void expectBad(const std::string& text, std::initializer_list<std::string> parts) {
    expectDataError([&] { parseCameraConf(text, "bad.conf"); }, parts);
    expectDataError([&] { parseCameraConf(text, "bad.conf"); }, {"bad.conf: "});
}

}  // namespace

TEST(CameraConf, ParsesRealFormat) {
    const CameraConf conf = parseCameraConf(join(sampleLines()), "s.conf");
    EXPECT_EQ(conf.dataset, "matterport");
    EXPECT_EQ(conf.depthDirectory, "undistorted_depth_images");
    EXPECT_EQ(conf.colorDirectory, "undistorted_color_images");
    ASSERT_EQ(conf.images.size(), 3u);
    const ConfImage& a = conf.images[0];
    EXPECT_EQ(a.depthName, "aa11_d0_0.png");
    EXPECT_EQ(a.colorName, "aa11_i0_0.jpg");
    EXPECT_EQ(a.pano, "aa11");
    EXPECT_EQ(a.camera, 0);
    EXPECT_EQ(a.yaw, 0);
    EXPECT_DOUBLE_EQ(a.intrinsics.fx, 1076.45);
    EXPECT_DOUBLE_EQ(a.intrinsics.fy, 1075.99);
    EXPECT_DOUBLE_EQ(a.intrinsics.cx, 629.163);
    EXPECT_DOUBLE_EQ(a.intrinsics.cy, 522.276);
    EXPECT_EQ(a.intrinsics.width, 0);  // not in the file
    EXPECT_EQ(a.intrinsics.height, 0);
    // Row-major: the translation is the last column.
    EXPECT_EQ(a.camToWorld.col(3), Eigen::Vector4d(2.5, -1.25, 1.5, 1));
    EXPECT_EQ(a.camToWorld(0, 2), 1);
    EXPECT_EQ(a.camToWorld(1, 0), 1);
    EXPECT_EQ(a.camToWorld(2, 1), 1);
    // The intrinsics apply to the scan lines after them.
    EXPECT_DOUBLE_EQ(conf.images[1].intrinsics.fx, 1076.45);
    const ConfImage& c = conf.images[2];
    EXPECT_EQ(c.pano, "bb22");
    EXPECT_EQ(c.camera, 1);
    EXPECT_EQ(c.yaw, 5);
    EXPECT_DOUBLE_EQ(c.intrinsics.fx, 1000);
    EXPECT_DOUBLE_EQ(c.intrinsics.cy, 512);

    const auto of = conf.imagesOf("aa11");
    ASSERT_EQ(of.size(), 2u);
    EXPECT_EQ(of[0], &conf.images[0]);
    EXPECT_EQ(of[1], &conf.images[1]);
    EXPECT_TRUE(conf.imagesOf("zz").empty());
}

TEST(CameraConf, ExtrinsicsFollowTheCameraConventions) {
    // Sample image 0: camera x -> world +y, camera y (up) -> world +z, camera z -> world +x, so
    // it looks along world -x with world z up.
    const CameraConf conf = parseCameraConf(join(sampleLines()), "s.conf");
    CameraView view{conf.images[0].intrinsics, conf.images[0].camToWorld};
    view.intrinsics.width = 1280;
    view.intrinsics.height = 1024;
    const Eigen::Vector3d centre = conf.images[0].camToWorld.block<3, 1>(0, 3);
    const auto seen = project(view, centre + Eigen::Vector3d(-3, 0, 0));
    ASSERT_TRUE(seen);
    EXPECT_NEAR(seen->x(), 629.163, 1e-9);
    EXPECT_NEAR(seen->y(), 522.276, 1e-9);
    EXPECT_NEAR(seen->z(), 3, 1e-12);
    const auto above = project(view, centre + Eigen::Vector3d(-3, 0, 1));
    ASSERT_TRUE(above);
    EXPECT_LT(above->y(), 522.276);  // world up is image up
    EXPECT_FALSE(project(view, centre + Eigen::Vector3d(3, 0, 0)));
}

TEST(CameraConf, RoundTripsThroughFile) {
    CameraConf conf;
    for (int cam = 0; cam < 3; ++cam) {
        for (int yaw = 0; yaw < 6; ++yaw) {
            ConfImage img;
            img.pano = "p0f3a9";
            img.camera = cam;
            img.yaw = yaw;
            img.depthName =
                cam == 2 ? ""
                         : "p0f3a9_d" + std::to_string(cam) + "_" + std::to_string(yaw) + ".png";
            img.colorName =
                cam == 2 ? ""
                         : "p0f3a9_i" + std::to_string(cam) + "_" + std::to_string(yaw) + ".jpg";
            img.intrinsics.fx = 320.0 / std::tan(0.5) + cam * 1e-9;
            img.intrinsics.fy = img.intrinsics.fx;
            img.intrinsics.cx = 319.5;
            img.intrinsics.cy = 255.5 + cam / 3.0;
            img.camToWorld = lookPose({1.0 / 3.0, -2.7, 1.51}, yaw * M_PI / 3, (cam - 1) * 0.5);
            conf.images.push_back(img);
        }
    }
    TempDir dir;
    const auto path = dir.path() / "scan" / "undistorted_camera_parameters" / "scan.conf";
    writeCameraConf(path, conf);
    const CameraConf back = readCameraConf(path);
    ASSERT_EQ(back.images.size(), conf.images.size());
    for (size_t i = 0; i < conf.images.size(); ++i) {
        const ConfImage& a = conf.images[i];
        const ConfImage& b = back.images[i];
        EXPECT_EQ(b.pano, a.pano);
        EXPECT_EQ(b.camera, a.camera);
        EXPECT_EQ(b.yaw, a.yaw);
        EXPECT_EQ(b.depthName,
                  "p0f3a9_d" + std::to_string(a.camera) + "_" + std::to_string(a.yaw) + ".png");
        EXPECT_EQ(b.colorName,
                  "p0f3a9_i" + std::to_string(a.camera) + "_" + std::to_string(a.yaw) + ".jpg");
        EXPECT_EQ(b.intrinsics.fx, a.intrinsics.fx);  // exact: shortest round-trip digits
        EXPECT_EQ(b.intrinsics.fy, a.intrinsics.fy);
        EXPECT_EQ(b.intrinsics.cx, a.intrinsics.cx);
        EXPECT_EQ(b.intrinsics.cy, a.intrinsics.cy);
        EXPECT_EQ(b.camToWorld, a.camToWorld);
    }
    EXPECT_EQ(back.imagesOf("p0f3a9").size(), 18u);
}

TEST(CameraConf, SplitsImageNames) {
    std::string pano;
    int cam = -1, yaw = -1;
    ASSERT_TRUE(splitImageName("a_b_c_d2_5.png", 'd', "png", pano, cam, yaw));
    EXPECT_EQ(pano, "a_b_c");
    EXPECT_EQ(cam, 2);
    EXPECT_EQ(yaw, 5);
    ASSERT_TRUE(splitImageName("x_i10_0.jpg", 'i', "jpg", pano, cam, yaw));
    EXPECT_EQ(cam, 10);
    EXPECT_FALSE(splitImageName("x_i1_0.jpg", 'd', "jpg", pano, cam, yaw));
    EXPECT_FALSE(splitImageName("x_d1_0.jpg", 'd', "png", pano, cam, yaw));
    EXPECT_FALSE(splitImageName("_d1_0.png", 'd', "png", pano, cam, yaw));
    EXPECT_FALSE(splitImageName("x_d_0.png", 'd', "png", pano, cam, yaw));
    EXPECT_FALSE(splitImageName("x_d1_.png", 'd', "png", pano, cam, yaw));
    EXPECT_FALSE(splitImageName("x_d-1_0.png", 'd', "png", pano, cam, yaw));
    EXPECT_FALSE(splitImageName("x_d1_+2.png", 'd', "png", pano, cam, yaw));
    EXPECT_FALSE(splitImageName("d1_0.png", 'd', "png", pano, cam, yaw));
    EXPECT_FALSE(splitImageName(".png", 'd', "png", pano, cam, yaw));
    EXPECT_FALSE(splitImageName("x_d1_0", 'd', "png", pano, cam, yaw));
}

TEST(CameraConf, MissingFile) {
    TempDir dir;
    expectDataError([&] { readCameraConf(dir.path() / "gone.conf"); }, {"gone.conf", "not found"});
}

TEST(CameraConf, RejectsBadLines) {
    expectBad(withLine(2, "depth_folder undistorted_depth_images"),
              {"line 3", "unknown keyword 'depth_folder'"});
    expectBad(withLine(5, ""), {"line 6", "scan line before any intrinsics_matrix"});
    expectBad(withLine(5, "intrinsics_matrix 1076.45 0 629.163  0 1075.99 522.276  0 0"),
              {"line 6", "intrinsics_matrix line has 9 fields, expected 10"});
    expectBad(withLine(5, "intrinsics_matrix 1076.45 0.1 629.163  0 1075.99 522.276  0 0 1"),
              {"line 6", "fx 0 cx 0 fy cy 0 0 1"});
    expectBad(withLine(5, "intrinsics_matrix -1 0 629.163  0 1075.99 522.276  0 0 1"),
              {"line 6", "positive"});
    expectBad(withLine(5, "intrinsics_matrix 1076.45 0 c  0 1075.99 522.276  0 0 1"),
              {"line 6", "'c'", "not a finite number"});
    expectBad(withLine(6, "scan aa11_d0_0.png aa11_i0_0.jpg 0 0 1 2.5  1 0 0 -1.25  0 1 0 1.5"),
              {"line 7", "scan line has 15 fields, expected 19"});
    expectBad(withLine(6,
                       "scan aa11_d0_0.png aa11_i0_0.jpg 0 0 1 2.5  1 0 0 -1.25  0 1 0 nan"
                       "  0 0 0 1"),
              {"line 7", "'nan'"});
    expectBad(withLine(6,
                       "scan aa11_d0_0.png aa11_i0_0.jpg 0 0 1 2.5  1 0 0 -1.25  0 1 0 1.5"
                       "  0 0 1 1"),
              {"line 7", "last row"});
    expectBad(withLine(6,
                       "scan aa11_d0_0.png aa11_i0_0.jpg 0 0 2 2.5  1 0 0 -1.25  0 1 0 1.5"
                       "  0 0 0 1"),
              {"line 7", "orthonormal"});
    expectBad(withLine(6,
                       "scan aa11_d0_0.png aa11_i0_0.jpg 0 0 -1 2.5  1 0 0 -1.25  0 1 0 1.5"
                       "  0 0 0 1"),
              {"line 7", "right-handed"});
    expectBad(withLine(7, "scan aa11_0_1.png aa11_i0_1.jpg " + std::string(kIdentity)),
              {"line 8", "depth image name 'aa11_0_1.png'"});
    expectBad(withLine(7, "scan aa11_d0_1.png aa11_i0_1.png " + std::string(kIdentity)),
              {"line 8", "color image name"});
    expectBad(withLine(7, "scan aa11_d0_1.png aa11_i0_2.jpg " + std::string(kIdentity)),
              {"line 8", "does not match"});
    expectBad(withLine(0, "dataset matterport extra"), {"line 1", "dataset line has 3 fields"});
}

TEST(CameraConf, RejectsBadImageCount) {
    expectBad(withLine(1, "n_images 4"), {"line 2", "n_images is 4, the file has 3 scan lines"});
    expectBad(withLine(1, "n_images three"), {"line 2", "'three'"});
    expectBad(withLine(1, "n_images -3"), {"line 2", "negative"});
    expectBad(withLine(1, ""), {"no n_images line"});
    auto lines = sampleLines();
    lines.push_back("n_images 3");
    expectBad(join(lines), {"line 11", "second n_images"});
    lines.pop_back();
    lines.push_back("dataset matterport");
    expectBad(join(lines), {"line 11", "second dataset"});
}

TEST(CameraConf, WriterRejectsWhatTheReaderWould) {
    CameraConf conf = parseCameraConf(join(sampleLines()), "s.conf");
    TempDir dir;
    const auto path = dir.path() / "w.conf";
    {
        CameraConf b = conf;
        b.images[1].colorName = "aa11_i0_2.jpg";
        expectDataError([&] { writeCameraConf(path, b); }, {"w.conf", "aa11_i0_2.jpg"});
    }
    {
        CameraConf b = conf;
        b.images[0].camToWorld(0, 3) = INFINITY;
        expectDataError([&] { writeCameraConf(path, b); }, {"w.conf", "not finite"});
    }
    {
        CameraConf b = conf;
        b.dataset = "matter port";
        expectDataError([&] { writeCameraConf(path, b); }, {"w.conf", "whitespace"});
    }
    EXPECT_FALSE(std::filesystem::exists(path));
}
