#pragma once
// GlContext: an OpenGL 3.3 core context behind one interface, chosen by name. "osmesa" renders
// offscreen (no display needed); "glfw" opens a real window; "auto" tries glfw when a display is
// set and falls back to osmesa. No GL types here: app code needs no GL headers.
#include <memory>
#include <string>
#include <vector>

struct GLFWwindow;

namespace proreff {

class GlContext {
  public:
    virtual ~GlContext() = default;
    GlContext(const GlContext&) = delete;
    GlContext& operator=(const GlContext&) = delete;

    /// Makes this context current on the calling thread and points the GL loader at its backend.
    /// Call it again after using or destroying another context: the loader is process-wide.
    virtual void makeCurrent() = 0;
    /// Size of the default framebuffer in pixels.
    virtual int width() const = 0;
    virtual int height() const = 0;
    /// Resizes the default framebuffer (osmesa: reallocates it; glfw: resizes the window).
    virtual void resize(int width, int height) = 0;
    /// Presents the frame (glfw); osmesa only finishes the GL commands.
    virtual void swapBuffers() = 0;
    /// True once the user asked to close the window; always false for osmesa.
    virtual bool shouldClose() const = 0;
    virtual void pollEvents() = 0;
    /// "osmesa" or "glfw".
    virtual const std::string& name() const = 0;
    /// The window of a glfw context (for the ImGui GLFW backend); nullptr for osmesa.
    virtual GLFWwindow* glfwWindow() const { return nullptr; }

    /// GL_RENDERER and GL_VERSION of this context, e.g. "llvmpipe (LLVM 15.0.6, 256 bits), 4.5
    /// ...".
    std::string description();

  protected:
    GlContext() = default;
    /// Called by makeCurrent() implementations first: releases another backend's current
    /// context (a GLX and an OSMesa context must not be current together on one thread).
    void becomeCurrent();
    /// Called by destructors.
    void forgetCurrent();
    /// Unbinds this context from the thread.
    virtual void releaseCurrent() = 0;
};

/// The backend names createContext() accepts.
std::vector<std::string> knownContextBackends();

/// Creates a current context with a default framebuffer of w x h pixels.
/// Throws UsageError listing the known backends for an unknown name, std::runtime_error when the
/// backend cannot create a 3.3 core context (e.g. "glfw" without a display).
std::unique_ptr<GlContext> createContext(const std::string& backend, int w, int h,
                                         const std::string& title = "ProReFF Studio");

/// True when an X11 or Wayland display is named in the environment.
bool displayAvailable();

}  // namespace proreff
