#include "renderer/gl_context.h"

#include <fmt/core.h>

#include <cstdlib>
#include <exception>

#include "core/errors.h"
#include "renderer/context_backends.h"
#include "renderer/gl_api.h"

namespace proreff {

namespace {
GlContext*& currentContext() {
    thread_local GlContext* current = nullptr;
    return current;
}
}  // namespace

void GlContext::becomeCurrent() {
    GlContext*& current = currentContext();
    if (current && current != this && current->name() != name()) current->releaseCurrent();
    current = this;
}

void GlContext::forgetCurrent() {
    if (currentContext() == this) currentContext() = nullptr;
}

std::string GlContext::description() {
    makeCurrent();
    auto str = [](GLenum e) {
        const auto* s = reinterpret_cast<const char*>(glGetString(e));
        return std::string(s ? s : "?");
    };
    return str(GL_RENDERER) + ", " + str(GL_VERSION);
}

std::vector<std::string> knownContextBackends() {
    return {"auto", "glfw", "osmesa"};
}

bool displayAvailable() {
    const char* x11 = std::getenv("DISPLAY");
    const char* wayland = std::getenv("WAYLAND_DISPLAY");
    return (x11 && *x11) || (wayland && *wayland);
}

std::unique_ptr<GlContext> createContext(const std::string& backend, int w, int h,
                                         const std::string& title) {
    if (w <= 0 || h <= 0) {
        throw UsageError(fmt::format("context size must be positive, got {}x{}", w, h));
    }
    if (backend == "osmesa") return detail::createOsMesaContext(w, h);
    if (backend == "glfw") return detail::createGlfwContext(w, h, title);
    if (backend == "auto") {
        if (displayAvailable()) {
            try {
                return detail::createGlfwContext(w, h, title);
            } catch (const std::exception& e) {
                fmt::print(stderr, "proreff: no window ({}); rendering offscreen with osmesa\n",
                           e.what());
            }
        }
        return detail::createOsMesaContext(w, h);
    }
    throw UsageError(fmt::format("unknown GL backend '{}' (known: auto, glfw, osmesa)", backend));
}

}  // namespace proreff
