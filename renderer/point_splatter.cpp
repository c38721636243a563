#include "renderer/point_splatter.h"

#include <algorithm>
#include <cmath>
#include <thread>

#include "core/util/parallel.h"
#include "renderer/gl_api.h"
#include "renderer/shader_program.h"

namespace proreff::detail {

namespace {

uint32_t pack(const Eigen::Vector3f& c) {
    auto byte = [](float v) {
        return static_cast<uint32_t>(std::lround(std::clamp(v, 0.f, 1.f) * 255.f));
    };
    return byte(c.x()) | (byte(c.y()) << 8) | (byte(c.z()) << 16) | 0xff000000u;
}

/// Splats points [begin, end) into one colour + depth image of w x h (depth cleared to 2).
void splatRange(const SplatInput& in, const Eigen::Matrix4f& vp, size_t begin, size_t end, int w,
                int h, uint32_t* colorOut, float* depthOut) {
    const auto& pos = *in.positions;
    const float half = std::max(in.pointSize, 1.f) * 0.5f, r2 = half * half;
    const float fw = static_cast<float>(w), fh = static_cast<float>(h);
    const uint32_t uniform = pack(in.uniformColor), nan = pack(in.nanColor);
    for (size_t i = begin; i < end; ++i) {
        if (in.visible && !(*in.visible)[i]) continue;
        const Eigen::Vector4f clip = vp * Eigen::Vector4f(pos[i].x(), pos[i].y(), pos[i].z(), 1.f);
        if (clip.w() <= 0.f) continue;
        const float inv = 1.f / clip.w();
        const float zn = clip.z() * inv;
        if (zn < -1.f || zn > 1.f) continue;
        const float x = (clip.x() * inv + 1.f) * 0.5f * fw, y = (clip.y() * inv + 1.f) * 0.5f * fh;
        // Pixel centres c with x - half <= c < x + half.
        const int x0 = std::max(0, static_cast<int>(std::ceil(x - half - 0.5f)));
        const int x1 = std::min(w - 1, static_cast<int>(std::ceil(x + half - 0.5f)) - 1);
        const int y0 = std::max(0, static_cast<int>(std::ceil(y - half - 0.5f)));
        const int y1 = std::min(h - 1, static_cast<int>(std::ceil(y + half - 0.5f)) - 1);
        if (x0 > x1 || y0 > y1) continue;
        const float depth = zn * 0.5f + 0.5f;
        uint32_t color = uniform;
        if (in.mode == 1) {
            const float s = (*in.scalars)[i];
            if (std::isnan(s)) {
                color = nan;
            } else {
                const float t = std::clamp((s - in.rangeMin) * in.rangeScale, 0.f, 1.f);
                const auto& c = (*in.lut)[static_cast<size_t>(t * 255.f + 0.5f)];
                color = c[0] | (c[1] << 8) | (c[2] << 16) | 0xff000000u;
            }
        } else if (in.mode == 2) {
            color = pack((*in.colors)[i]);
        }
        for (int py = y0; py <= y1; ++py) {
            const size_t row = static_cast<size_t>(py) * static_cast<size_t>(w);
            const float dy = static_cast<float>(py) + 0.5f - y;
            for (int px = x0; px <= x1; ++px) {
                if (in.round) {
                    const float dx = static_cast<float>(px) + 0.5f - x;
                    if (dx * dx + dy * dy > r2) continue;
                }
                float& d = depthOut[row + static_cast<size_t>(px)];
                if (depth < d) {
                    d = depth;
                    colorOut[row + static_cast<size_t>(px)] = color;
                }
            }
        }
    }
}

}  // namespace

PointSplatter::PointSplatter()
    : program_(std::make_unique<ShaderProgram>("splat_vert.glsl", "splat_frag.glsl")) {
    glGenVertexArrays(1, &vao_);
    GLuint tex[2];
    glGenTextures(2, tex);
    colorTex_ = tex[0];
    depthTex_ = tex[1];
}

PointSplatter::~PointSplatter() {
    if (!glDeleteTextures) return;
    const GLuint tex[2] = {colorTex_, depthTex_};
    glDeleteTextures(2, tex);
    glDeleteVertexArrays(1, &vao_);
}

void PointSplatter::resize(int w, int h) {
    if (w == width_ && h == height_) return;
    width_ = w;
    height_ = h;
    color_.assign(static_cast<size_t>(w) * static_cast<size_t>(h), 0);
    depth_.assign(color_.size(), 2.f);
    auto setup = [&](GLuint tex, GLint internal, GLenum format, GLenum type) {
        glBindTexture(GL_TEXTURE_2D, tex);
        glTexImage2D(GL_TEXTURE_2D, 0, internal, w, h, 0, format, type, nullptr);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    };
    setup(colorTex_, GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE);
    setup(depthTex_, GL_R32F, GL_RED, GL_FLOAT);
    glBindTexture(GL_TEXTURE_2D, 0);
}

void PointSplatter::draw(const SplatInput& in, const Eigen::Matrix4f& vp) {
    GLint viewport[4] = {0, 0, 0, 0};
    glGetIntegerv(GL_VIEWPORT, viewport);
    const int w = viewport[2], h = viewport[3];
    if (w <= 0 || h <= 0 || !in.positions || in.positions->empty()) return;
    resize(w, h);
    std::fill(depth_.begin(), depth_.end(), 2.f);

    // Contiguous ranges of points, each into its own image, merged in range order with the
    // depth test's strict less: a pixel keeps the first point of least depth, exactly as one
    // pass over all points would.
    const size_t n = in.positions->size();
    const int hardware = threads_ > 0 ? threads_ : int(std::thread::hardware_concurrency());
    const size_t parts = std::clamp<size_t>(n / kPointsPerThread, 1, size_t(std::max(1, hardware)));
    extraColor_.resize(parts - 1);
    extraDepth_.resize(parts - 1);
    parallelFor(
        parts,
        [&](size_t t) {
            uint32_t* color = color_.data();
            float* depth = depth_.data();
            if (t > 0) {
                extraColor_[t - 1].resize(color_.size());
                extraDepth_[t - 1].assign(depth_.size(), 2.f);
                color = extraColor_[t - 1].data();
                depth = extraDepth_[t - 1].data();
            }
            splatRange(in, vp, n * t / parts, n * (t + 1) / parts, w, h, color, depth);
        },
        int(parts));
    for (size_t t = 1; t < parts; ++t) {
        const float* depth = extraDepth_[t - 1].data();
        const uint32_t* color = extraColor_[t - 1].data();
        for (size_t p = 0; p < depth_.size(); ++p)
            if (depth[p] < depth_[p]) {
                depth_[p] = depth[p];
                color_[p] = color[p];
            }
    }

    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, colorTex_);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, color_.data());
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, depthTex_);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, w, h, GL_RED, GL_FLOAT, depth_.data());
    program_->use();
    program_->set("uColor", 0);
    program_->set("uDepth", 1);
    glUniform2i(glGetUniformLocation(program_->id(), "uOrigin"), viewport[0], viewport[1]);
    glEnable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    glBindVertexArray(vao_);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
    glBindTexture(GL_TEXTURE_2D, 0);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, 0);
}

}  // namespace proreff::detail
