// The windowed backend: a GLFW window with a 3.3 core context (GLX under X11 or Xvfb).
#include "renderer/gl_api.h"
// gl_api.h first; GLFW must not pull in its own GL header.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <fmt/core.h>

#include <stdexcept>
#include <string>

#include "renderer/context_backends.h"

namespace proreff::detail {

namespace {

std::string& lastGlfwError() {
    static std::string message;
    return message;
}

void onGlfwError(int code, const char* description) {
    lastGlfwError() = fmt::format("GLFW error {}: {}", code, description ? description : "");
}

int& liveWindows() {
    static int count = 0;
    return count;
}

gl::Proc glfwProc(const char* name) {
    return glfwGetProcAddress(name);
}

class GlfwContext final : public GlContext {
  public:
    GlfwContext(int w, int h, const std::string& title) {
        glfwSetErrorCallback(&onGlfwError);
        if (liveWindows() == 0 && !glfwInit()) {
            throw std::runtime_error("cannot initialise GLFW (" + lastGlfwError() + ")");
        }
        glfwDefaultWindowHints();
        glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
        glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
        glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
        window_ = glfwCreateWindow(w, h, title.c_str(), nullptr, nullptr);
        if (!window_) {
            if (liveWindows() == 0) glfwTerminate();
            throw std::runtime_error("cannot open a 3.3 core GLFW window (" + lastGlfwError() +
                                     ")");
        }
        ++liveWindows();
        makeCurrent();
        glfwSwapInterval(0);
    }
    ~GlfwContext() override {
        forgetCurrent();
        glfwDestroyWindow(window_);
        // GLFW unloads libGL on terminate: the loaded pointers would dangle.
        if (gl::loadedBackend() == name_) gl::unloadFunctions();
        if (--liveWindows() == 0) glfwTerminate();
    }

    void makeCurrent() override {
        becomeCurrent();
        glfwMakeContextCurrent(window_);
        if (gl::loadedBackend() != name_) gl::loadFunctions(&glfwProc, name_);
    }
    int width() const override {
        int w = 0, h = 0;
        glfwGetFramebufferSize(window_, &w, &h);
        return w;
    }
    int height() const override {
        int w = 0, h = 0;
        glfwGetFramebufferSize(window_, &w, &h);
        return h;
    }
    void resize(int w, int h) override { glfwSetWindowSize(window_, w, h); }
    void swapBuffers() override { glfwSwapBuffers(window_); }
    bool shouldClose() const override { return glfwWindowShouldClose(window_) != 0; }
    void pollEvents() override { glfwPollEvents(); }
    const std::string& name() const override { return name_; }
    GLFWwindow* glfwWindow() const override { return window_; }

  protected:
    void releaseCurrent() override { glfwMakeContextCurrent(nullptr); }

  private:
    GLFWwindow* window_ = nullptr;
    std::string name_ = "glfw";
};

}  // namespace

std::unique_ptr<GlContext> createGlfwContext(int w, int h, const std::string& title) {
    return std::make_unique<GlfwContext>(w, h, title);
}

}  // namespace proreff::detail
