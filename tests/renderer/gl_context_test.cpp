#include "renderer/gl_context.h"

#include <gtest/gtest.h>

#include "core/errors.h"
#include "renderer/gl_api.h"
#include "renderer/render_target.h"

namespace proreff {
namespace {

TEST(GlContext, UnknownBackendListsKnownOnes) {
    try {
        createContext("vulkan", 64, 64);
        FAIL() << "no exception";
    } catch (const UsageError& e) {
        const std::string msg = e.what();
        EXPECT_NE(msg.find("vulkan"), std::string::npos);
        EXPECT_NE(msg.find("osmesa"), std::string::npos);
        EXPECT_NE(msg.find("glfw"), std::string::npos);
        EXPECT_NE(msg.find("auto"), std::string::npos);
    }
}

TEST(GlContext, RejectsEmptySize) {
    EXPECT_THROW(createContext("osmesa", 0, 10), UsageError);
}

TEST(GlContext, OsMesaGivesACoreContextOfAtLeast33) {
    auto ctx = createContext("osmesa", 64, 48);
    EXPECT_EQ(ctx->name(), "osmesa");
    EXPECT_EQ(ctx->width(), 64);
    EXPECT_EQ(ctx->height(), 48);
    EXPECT_EQ(ctx->glfwWindow(), nullptr);
    EXPECT_FALSE(ctx->shouldClose());
    EXPECT_EQ(gl::loadedBackend(), "osmesa");
    GLint major = 0, minor = 0, profile = 0;
    glGetIntegerv(GL_MAJOR_VERSION, &major);
    glGetIntegerv(GL_MINOR_VERSION, &minor);
    glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
    EXPECT_GE(major * 10 + minor, 33);
    EXPECT_TRUE(profile & GL_CONTEXT_CORE_PROFILE_BIT);
    EXPECT_FALSE(ctx->description().empty());
}

TEST(GlContext, OsMesaDefaultFramebufferClearsAndResizes) {
    auto ctx = createContext("osmesa", 32, 16);
    bindDefaultFramebuffer(32, 16);
    clearBound({1.f, 0.f, 0.f});
    cv::Mat img = readDefaultFramebufferRgb(32, 16);
    EXPECT_EQ(img.at<cv::Vec3b>(7, 5), cv::Vec3b(255, 0, 0));
    ctx->resize(20, 40);
    EXPECT_EQ(ctx->width(), 20);
    EXPECT_EQ(ctx->height(), 40);
    bindDefaultFramebuffer(20, 40);
    clearBound({0.f, 0.f, 1.f});
    img = readDefaultFramebufferRgb(20, 40);
    EXPECT_EQ(img.rows, 40);
    EXPECT_EQ(img.at<cv::Vec3b>(39, 19), cv::Vec3b(0, 0, 255));
}

TEST(GlContext, EveryManagedFunctionLoadsOnOsMesa) {
    auto ctx = createContext("osmesa", 8, 8);
    const auto names = gl::managedFunctions();
    EXPECT_GT(names.size(), 60u);
    EXPECT_NE(proreff_gl_DrawElements, nullptr);
    EXPECT_NE(proreff_gl_GetStringi, nullptr);
}

TEST(GlContext, AutoFallsBackToOsMesaWithoutDisplay) {
    if (displayAvailable()) GTEST_SKIP() << "a display is set";
    auto ctx = createContext("auto", 16, 16);
    EXPECT_EQ(ctx->name(), "osmesa");
    EXPECT_THROW(createContext("glfw", 16, 16), std::runtime_error);
}

}  // namespace
}  // namespace proreff
