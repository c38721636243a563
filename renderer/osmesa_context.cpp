// The offscreen backend: an OSMesa (llvmpipe) 3.3 core context rendering into host memory.
#include "renderer/gl_api.h"
// gl_api.h first: osmesa.h includes GL/gl.h.
#include <GL/osmesa.h>
#include <fmt/core.h>

#include <cstdint>
#include <stdexcept>
#include <vector>

#include "renderer/context_backends.h"

namespace proreff::detail {

namespace {

gl::Proc osmesaProc(const char* name) {
    return OSMesaGetProcAddress(name);
}

class OsMesaContext final : public GlContext {
  public:
    OsMesaContext(int w, int h) {
        const int attribs[] = {OSMESA_FORMAT,
                               OSMESA_RGBA,
                               OSMESA_DEPTH_BITS,
                               24,
                               OSMESA_STENCIL_BITS,
                               8,
                               OSMESA_PROFILE,
                               OSMESA_CORE_PROFILE,
                               OSMESA_CONTEXT_MAJOR_VERSION,
                               3,
                               OSMESA_CONTEXT_MINOR_VERSION,
                               3,
                               0};
        ctx_ = OSMesaCreateContextAttribs(attribs, nullptr);
        if (!ctx_) throw std::runtime_error("OSMesa: cannot create a 3.3 core profile context");
        resize(w, h);
    }
    ~OsMesaContext() override {
        forgetCurrent();
        if (ctx_) OSMesaDestroyContext(ctx_);
    }

    void makeCurrent() override {
        becomeCurrent();
        if (!OSMesaMakeCurrent(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, width_, height_)) {
            throw std::runtime_error(
                fmt::format("OSMesa: cannot make the {}x{} context current", width_, height_));
        }
        if (gl::loadedBackend() != name_) gl::loadFunctions(&osmesaProc, name_);
    }
    int width() const override { return width_; }
    int height() const override { return height_; }
    void resize(int w, int h) override {
        width_ = w;
        height_ = h;
        buffer_.assign(static_cast<size_t>(w) * static_cast<size_t>(h) * 4, 0);
        makeCurrent();
    }
    void swapBuffers() override { glFinish(); }
    bool shouldClose() const override { return false; }
    void pollEvents() override {}
    const std::string& name() const override { return name_; }

  protected:
    void releaseCurrent() override { OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0); }

  private:
    OSMesaContext ctx_ = nullptr;
    std::vector<uint8_t> buffer_;
    int width_ = 0, height_ = 0;
    std::string name_ = "osmesa";
};

}  // namespace

std::unique_ptr<GlContext> createOsMesaContext(int w, int h) {
    return std::make_unique<OsMesaContext>(w, h);
}

}  // namespace proreff::detail
