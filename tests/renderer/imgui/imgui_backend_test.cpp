// Dear ImGui's OpenGL3 backend compiled on our loader draws a window in both contexts.
#include <gtest/gtest.h>
#include <imgui.h>
#include <imgui_impl_opengl3.h>

#include "renderer/gl_api.h"
#include "renderer/gl_context.h"
#include "renderer/render_target.h"

namespace proreff {
namespace {

// One frame: a 120x80 window at (20, 30) with a button, over a clear colour; returns the pixels.
cv::Mat drawImGuiFrame(GlContext& ctx) {
    ctx.makeCurrent();
    IMGUI_CHECKVERSION();
    ImGuiContext* imgui = ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;
    io.DisplaySize = ImVec2(static_cast<float>(ctx.width()), static_cast<float>(ctx.height()));
    io.DeltaTime = 1.f / 60.f;
    ImGui::StyleColorsDark();
    ImGui::GetStyle().Colors[ImGuiCol_WindowBg] = ImVec4(0.f, 0.8f, 0.f, 1.f);
    EXPECT_TRUE(ImGui_ImplOpenGL3_Init("#version 330"));
    cv::Mat pixels;
    for (int frame = 0; frame < 2; ++frame) {  // the first frame only lays out
        ImGui_ImplOpenGL3_NewFrame();
        ImGui::NewFrame();
        ImGui::SetNextWindowPos(ImVec2(20, 30));
        ImGui::SetNextWindowSize(ImVec2(120, 80));
        ImGui::Begin("Loader test", nullptr, ImGuiWindowFlags_NoCollapse);
        ImGui::Text("ProReFF");
        ImGui::Button("OK");
        ImGui::End();
        ImGui::Render();
        bindDefaultFramebuffer(ctx.width(), ctx.height());
        clearBound({0.f, 0.f, 1.f});
        ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
        pixels = readDefaultFramebufferRgb(ctx.width(), ctx.height());
        ctx.swapBuffers();
    }
    ImGui_ImplOpenGL3_Shutdown();
    ImGui::DestroyContext(imgui);
    return pixels;
}

void expectWindowDrawn(const cv::Mat& img) {
    ASSERT_EQ(img.cols, 200);
    ASSERT_EQ(img.rows, 150);
    EXPECT_EQ(img.at<cv::Vec3b>(5, 5), cv::Vec3b(0, 0, 255));      // outside: clear colour
    EXPECT_EQ(img.at<cv::Vec3b>(140, 190), cv::Vec3b(0, 0, 255));  // outside, bottom right
    EXPECT_EQ(img.at<cv::Vec3b>(100, 130), cv::Vec3b(0, 204, 0));  // window body, lower right
    // Text and the button make more than the two colours inside the window.
    int other = 0;
    for (int y = 30; y < 110; ++y) {
        for (int x = 20; x < 140; ++x) {
            const cv::Vec3b c = img.at<cv::Vec3b>(y, x);
            other += c != cv::Vec3b(0, 204, 0) && c != cv::Vec3b(0, 0, 255);
        }
    }
    EXPECT_GT(other, 300);
}

TEST(ImGuiBackend, DrawsIntoOsMesa) {
    auto ctx = createContext("osmesa", 200, 150);
    expectWindowDrawn(drawImGuiFrame(*ctx));
}

TEST(ImGuiBackend, DrawsIntoAGlfwWindow) {
    if (!displayAvailable()) GTEST_SKIP() << "no DISPLAY (run under xvfb-run)";
    auto ctx = createContext("glfw", 200, 150);
    ASSERT_EQ(ctx->name(), "glfw");
    expectWindowDrawn(drawImGuiFrame(*ctx));
}

TEST(ImGuiBackend, BothContextsInOneProcess) {
    if (!displayAvailable()) GTEST_SKIP() << "no DISPLAY (run under xvfb-run)";
    auto window = createContext("glfw", 200, 150);
    auto offscreen = createContext("osmesa", 200, 150);
    expectWindowDrawn(drawImGuiFrame(*offscreen));
    expectWindowDrawn(drawImGuiFrame(*window));
    expectWindowDrawn(drawImGuiFrame(*offscreen));
}

}  // namespace
}  // namespace proreff
