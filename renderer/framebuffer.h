#pragma once
// Internal: an offscreen framebuffer of colour textures plus a depth renderbuffer.
#include <vector>

namespace proreff::detail {

enum class ColorFormat { Rgba8, R32F, R16UI };

class Framebuffer {
  public:
    Framebuffer(int w, int h, std::vector<ColorFormat> colors);
    ~Framebuffer();
    Framebuffer(const Framebuffer&) = delete;
    Framebuffer& operator=(const Framebuffer&) = delete;

    /// Binds it for drawing with every colour attachment enabled and the viewport set.
    void bind() const;
    void resize(int w, int h);
    /// Reads attachment i row by row from GL row 0 into dst (tightly packed).
    void read(int attachment, void* dst) const;
    int width() const { return width_; }
    int height() const { return height_; }
    unsigned texture(int attachment) const { return textures_[attachment]; }

  private:
    void allocate();
    void release();
    int width_, height_;
    std::vector<ColorFormat> formats_;
    std::vector<unsigned> textures_;
    unsigned fbo_ = 0, depth_ = 0;
};

}  // namespace proreff::detail
