#include "renderer/framebuffer.h"

#include <fmt/core.h>

#include <stdexcept>

#include "renderer/gl_api.h"

namespace proreff::detail {

namespace {

struct GlFormat {
    GLint internal;
    GLenum format, type;
};

GlFormat glFormat(ColorFormat f) {
    switch (f) {
        case ColorFormat::Rgba8:
            return {GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE};
        case ColorFormat::R32F:
            return {GL_R32F, GL_RED, GL_FLOAT};
        case ColorFormat::R16UI:
            return {GL_R16UI, GL_RED_INTEGER, GL_UNSIGNED_SHORT};
    }
    return {GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE};
}

}  // namespace

Framebuffer::Framebuffer(int w, int h, std::vector<ColorFormat> colors)
    : width_(w), height_(h), formats_(std::move(colors)) {
    if (w <= 0 || h <= 0) {
        throw std::invalid_argument(fmt::format("framebuffer size must be positive: {}x{}", w, h));
    }
    allocate();
}

Framebuffer::~Framebuffer() {
    release();
}

void Framebuffer::allocate() {
    glGenFramebuffers(1, &fbo_);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    textures_.assign(formats_.size(), 0);
    glGenTextures(static_cast<GLsizei>(textures_.size()), textures_.data());
    for (size_t i = 0; i < formats_.size(); ++i) {
        const GlFormat f = glFormat(formats_[i]);
        glBindTexture(GL_TEXTURE_2D, textures_[i]);
        glTexImage2D(GL_TEXTURE_2D, 0, f.internal, width_, height_, 0, f.format, f.type, nullptr);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(i),
                               GL_TEXTURE_2D, textures_[i], 0);
    }
    glBindTexture(GL_TEXTURE_2D, 0);
    glGenRenderbuffers(1, &depth_);
    glBindRenderbuffer(GL_RENDERBUFFER, depth_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width_, height_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
        release();
        throw std::runtime_error(
            fmt::format("offscreen framebuffer incomplete (0x{:04x})", status));
    }
}

void Framebuffer::release() {
    if (!glDeleteFramebuffers) return;  // the loader is gone with its context
    if (fbo_) glDeleteFramebuffers(1, &fbo_);
    if (depth_) glDeleteRenderbuffers(1, &depth_);
    if (!textures_.empty()) {
        glDeleteTextures(static_cast<GLsizei>(textures_.size()), textures_.data());
    }
    fbo_ = depth_ = 0;
    textures_.clear();
}

void Framebuffer::bind() const {
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    GLenum buffers[8];
    for (size_t i = 0; i < formats_.size() && i < 8; ++i) {
        buffers[i] = GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(i);
    }
    glDrawBuffers(static_cast<GLsizei>(formats_.size()), buffers);
    glViewport(0, 0, width_, height_);
}

void Framebuffer::resize(int w, int h) {
    if (w == width_ && h == height_) return;
    release();
    width_ = w;
    height_ = h;
    allocate();
}

void Framebuffer::read(int attachment, void* dst) const {
    const GlFormat f = glFormat(formats_[static_cast<size_t>(attachment)]);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
    glReadBuffer(GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(attachment));
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width_, height_, f.format, f.type, dst);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
}

}  // namespace proreff::detail
