// `proreff bench render` prints one JSON line with the promised figures.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

namespace {

std::string runCommand(const std::string& cmd, int& status) {
    std::string out;
    FILE* pipe = popen(cmd.c_str(), "r");
    if (!pipe) return out;
    std::array<char, 4096> buf{};
    while (fgets(buf.data(), buf.size(), pipe)) out += buf.data();
    status = pclose(pipe);
    return out;
}

TEST(BenchRender, PrintsOneJsonLineOfFigures) {
    int status = -1;
    const std::string out =
        runCommand(std::string(PROREFF_BINARY) +
                       " bench render --images 4 --width 64 --height 48 --points 20000 "
                       "--backend osmesa 2>/dev/null",
                   status);
    ASSERT_EQ(status, 0) << out;
    ASSERT_EQ(std::count(out.begin(), out.end(), '\n'), 1) << out;
    const auto j = nlohmann::json::parse(out);
    EXPECT_EQ(j.at("bench"), "render");
    EXPECT_EQ(j.at("backend"), "osmesa");
    EXPECT_EQ(j.at("width"), 64);
    EXPECT_EQ(j.at("height"), 48);
    EXPECT_EQ(j.at("images"), 4);
    EXPECT_GT(j.at("boxes").get<int>(), 2000);
    for (const char* k : {"images_per_s", "ms_per_image", "readback_ms", "points_frame_ms"}) {
        EXPECT_GT(j.at(k).get<double>(), 0.0) << k;
    }
    EXPECT_GT(j.at("hit_share").get<double>(), 0.3);  // the cameras are inside the house
}

TEST(BenchRender, UnknownBackendFails) {
    int status = 0;
    const std::string out = runCommand(
        std::string(PROREFF_BINARY) + " bench render --images 1 --backend vulkan 2>&1", status);
    EXPECT_NE(status, 0);
    EXPECT_NE(out.find("osmesa"), std::string::npos) << out;
}

}  // namespace
