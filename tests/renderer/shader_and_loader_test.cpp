#include <gtest/gtest.h>

#include <cstring>

#include "core/errors.h"
#include "renderer/gl_api.h"
#include "renderer/gl_context.h"
#include "renderer/shader_program.h"

namespace proreff {
namespace {

TEST(ShaderProgram, EmbeddedShadersCompile) {
    auto ctx = createContext("osmesa", 8, 8);
    for (const char* stem : {"scene", "points", "lines", "markers", "splat"}) {
        const std::string s = stem;
        EXPECT_NO_THROW(ShaderProgram(s + "_vert.glsl", s + "_frag.glsl")) << stem;
    }
}

TEST(ShaderProgram, UnknownFileListsTheEmbeddedOnes) {
    try {
        shaderSource("nope.glsl");
        FAIL();
    } catch (const UsageError& e) {
        EXPECT_NE(std::string(e.what()).find("scene_vert.glsl"), std::string::npos);
    }
}

TEST(ShaderProgram, CompileErrorsCarryTheGlslLog) {
    auto ctx = createContext("osmesa", 8, 8);
    const std::string vs = shaderSource("lines_vert.glsl");
    try {
        ShaderProgram::fromSources(vs, "#version 330 core\nvoid main() { undefinedThing = 1; }\n",
                                   "broken.frag");
        FAIL();
    } catch (const std::runtime_error& e) {
        const std::string msg = e.what();
        EXPECT_NE(msg.find("fragment"), std::string::npos) << msg;
        EXPECT_NE(msg.find("broken.frag"), std::string::npos) << msg;
        EXPECT_NE(msg.find("undefinedThing"), std::string::npos) << msg;  // from the GLSL log
    }
    // A link error: a vertex stage that compiles but has no main().
    try {
        ShaderProgram::fromSources("#version 330 core\nvoid helper() {}\n",
                                   shaderSource("lines_frag.glsl"), "unlinked");
        FAIL();
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("unlinked"), std::string::npos);
    }
}

gl::Proc missingDrawArrays(const char* name) {
    if (std::strcmp(name, "glDrawArrays") == 0) return nullptr;
    return reinterpret_cast<gl::Proc>(&missingDrawArrays);  // never called
}

TEST(GlLoader, ReportsMissingFunctionsByName) {
    try {
        gl::loadFunctions(&missingDrawArrays, "fake");
        FAIL();
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("glDrawArrays"), std::string::npos);
        EXPECT_EQ(std::string(e.what()).find("glClear "), std::string::npos);
    }
    EXPECT_EQ(gl::loadedBackend(), "");
    gl::unloadFunctions();
    EXPECT_EQ(proreff_gl_Clear, nullptr);
    // makeCurrent() reloads the real functions.
    auto ctx = createContext("osmesa", 8, 8);
    EXPECT_EQ(gl::loadedBackend(), "osmesa");
    EXPECT_NE(proreff_gl_Clear, nullptr);
}

TEST(GlLoader, CoversEveryFunctionOfImGuisOpenGl3Backend) {
    // The list read from imgui_impl_opengl3.cpp (1.86); the backend test proves it draws.
    const char* imgui[] = {"ActiveTexture",
                           "AttachShader",
                           "BindBuffer",
                           "BindSampler",
                           "BindTexture",
                           "BindVertexArray",
                           "BlendEquation",
                           "BlendEquationSeparate",
                           "BlendFuncSeparate",
                           "BufferData",
                           "BufferSubData",
                           "CompileShader",
                           "CreateProgram",
                           "CreateShader",
                           "DeleteBuffers",
                           "DeleteProgram",
                           "DeleteShader",
                           "DeleteTextures",
                           "DeleteVertexArrays",
                           "DetachShader",
                           "Disable",
                           "DrawElements",
                           "DrawElementsBaseVertex",
                           "Enable",
                           "EnableVertexAttribArray",
                           "GenBuffers",
                           "GenTextures",
                           "GenVertexArrays",
                           "GetAttribLocation",
                           "GetIntegerv",
                           "GetProgramInfoLog",
                           "GetProgramiv",
                           "GetShaderInfoLog",
                           "GetShaderiv",
                           "GetString",
                           "GetStringi",
                           "GetUniformLocation",
                           "IsEnabled",
                           "IsProgram",
                           "LinkProgram",
                           "PixelStorei",
                           "PolygonMode",
                           "Scissor",
                           "ShaderSource",
                           "TexImage2D",
                           "TexParameteri",
                           "Uniform1i",
                           "UniformMatrix4fv",
                           "UseProgram",
                           "VertexAttribPointer",
                           "Viewport"};
    const auto managed = gl::managedFunctions();
    for (const char* f : imgui) {
        EXPECT_NE(std::find(managed.begin(), managed.end(), f), managed.end()) << f;
    }
}

}  // namespace
}  // namespace proreff
