#include "renderer/point_renderer.h"

#include <fmt/core.h>

#include <cmath>
#include <limits>

#include "core/errors.h"
#include "core/viz/colormap.h"
#include "renderer/gl_api.h"
#include "renderer/point_positions.h"
#include "renderer/point_splatter.h"
#include "renderer/shader_program.h"

namespace proreff {

namespace {

template <typename T>
void uploadArray(GLuint vbo, const std::vector<T>& data) {
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.size() * sizeof(T)), data.data(),
                 GL_DYNAMIC_DRAW);
}

}  // namespace

PointRenderer::PointRenderer()
    : program_(std::make_unique<ShaderProgram>("points_vert.glsl", "points_frag.glsl")) {
    glGenVertexArrays(1, &vao_);
    GLuint vbos[4];
    glGenBuffers(4, vbos);
    positionVbo_ = vbos[0];
    scalarVbo_ = vbos[1];
    colorVbo_ = vbos[2];
    visibleVbo_ = vbos[3];
    glBindVertexArray(vao_);
    glBindBuffer(GL_ARRAY_BUFFER, positionVbo_);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
    glBindBuffer(GL_ARRAY_BUFFER, scalarVbo_);
    glVertexAttribPointer(1, 1, GL_FLOAT, GL_FALSE, 0, nullptr);
    glBindBuffer(GL_ARRAY_BUFFER, colorVbo_);
    glVertexAttribPointer(2, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
    glBindBuffer(GL_ARRAY_BUFFER, visibleVbo_);
    glVertexAttribPointer(3, 1, GL_UNSIGNED_BYTE, GL_FALSE, 0, nullptr);
    glBindVertexArray(0);
    glGenTextures(1, &lutTexture_);
    uploadColormap();
    const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    const std::string name = renderer ? renderer : "";
    softwareGl_ = name.find("llvmpipe") != std::string::npos ||
                  name.find("softpipe") != std::string::npos ||
                  name.find("swrast") != std::string::npos;
}

PointPath PointRenderer::activePath() const {
    if (path_ != PointPath::Auto) return path_;
    return softwareGl_ ? PointPath::CpuSplat : PointPath::GlPoints;
}

PointRenderer::~PointRenderer() {
    if (!glDeleteBuffers) return;
    const GLuint vbos[4] = {positionVbo_, scalarVbo_, colorVbo_, visibleVbo_};
    glDeleteBuffers(4, vbos);
    glDeleteVertexArrays(1, &vao_);
    glDeleteTextures(1, &lutTexture_);
}

void PointRenderer::requireCount(size_t n, const char* what) const {
    if (n != count_) {
        throw UsageError(fmt::format("{} has {} entries for {} points", what, n, count_));
    }
}

void PointRenderer::resetCount(size_t n) {
    if (n != count_) {
        hasScalars_ = hasColors_ = hasMask_ = false;
        scalars_.clear();
        colors_.clear();
        visible_.clear();
        if (coloring_ != PointColoring::Uniform) coloring_ = PointColoring::Uniform;
    }
    count_ = n;
}

void PointRenderer::bindPositionBuffer(unsigned vbo) {
    glBindVertexArray(vao_);
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
    glBindVertexArray(0);
}

void PointRenderer::setPositions(const std::vector<Eigen::Vector3f>& positions) {
    resetCount(positions.size());
    if (shared_) bindPositionBuffer(positionVbo_), shared_ = nullptr;
    positions_ = positions;
    static_assert(sizeof(Eigen::Vector3f) == 3 * sizeof(float));
    uploadArray(positionVbo_, positions);
    ++uploads_.positions;
}

void PointRenderer::usePositions(const PointPositions& shared) {
    resetCount(shared.size());
    positions_.clear();
    positions_.shrink_to_fit();
    if (shared_ != &shared) bindPositionBuffer(shared.buffer());
    shared_ = &shared;
}

void PointRenderer::setScalars(const std::vector<float>& values) {
    requireCount(values.size(), "scalar array");
    uploadArray(scalarVbo_, values);
    scalars_ = values;
    hasScalars_ = true;
    coloring_ = PointColoring::Scalar;
    ++uploads_.scalars;
}

void PointRenderer::setColors(const std::vector<Eigen::Vector3f>& colors) {
    requireCount(colors.size(), "colour array");
    uploadArray(colorVbo_, colors);
    colors_ = colors;
    hasColors_ = true;
    coloring_ = PointColoring::Rgb;
    ++uploads_.colors;
}

void PointRenderer::setVisibility(const std::vector<uint8_t>& visible) {
    requireCount(visible.size(), "visibility mask");
    uploadArray(visibleVbo_, visible);
    visible_ = visible;
    hasMask_ = true;
    ++uploads_.visibility;
}

void PointRenderer::clearVisibility() {
    hasMask_ = false;
}

void PointRenderer::setColormap(const std::string& name) {
    colormapLut(name);  // validates before changing anything
    colormap_ = name;
    uploadColormap();
}

void PointRenderer::setRange(float minValue, float maxValue) {
    if (!std::isfinite(minValue) || !std::isfinite(maxValue)) {
        throw UsageError(
            fmt::format("colour range must be finite, got [{}, {}]", minValue, maxValue));
    }
    min_ = minValue;
    max_ = maxValue;
}

void PointRenderer::fitRangeToScalars() {
    float lo = std::numeric_limits<float>::infinity(), hi = -lo;
    for (float v : scalars_) {
        if (!std::isfinite(v)) continue;
        lo = std::min(lo, v);
        hi = std::max(hi, v);
    }
    if (lo <= hi) setRange(lo, hi);
}

void PointRenderer::uploadColormap() {
    const auto lut = colormapLut(colormap_);
    glBindTexture(GL_TEXTURE_1D, lutTexture_);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGB8, 256, 0, GL_RGB, GL_UNSIGNED_BYTE, lut.data());
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glBindTexture(GL_TEXTURE_1D, 0);
    ++uploads_.colormap;
}

void PointRenderer::draw(const Eigen::Matrix4f& view, const Eigen::Matrix4f& projection) {
    if (count_ == 0) return;
    PointColoring mode = coloring_;
    if ((mode == PointColoring::Scalar && !hasScalars_) ||
        (mode == PointColoring::Rgb && !hasColors_)) {
        mode = PointColoring::Uniform;
    }
    const float span = max_ - min_;
    if (activePath() == PointPath::CpuSplat) {
        if (!splatter_) splatter_ = std::make_unique<detail::PointSplatter>();
        const auto lut = colormapLut(colormap_);
        detail::SplatInput in;
        in.positions = shared_ ? &shared_->positions() : &positions_;
        in.scalars = &scalars_;
        in.colors = &colors_;
        in.visible = hasMask_ ? &visible_ : nullptr;
        in.lut = &lut;
        in.mode = static_cast<int>(mode);
        in.uniformColor = uniformColor_;
        in.nanColor = nanColor_;
        in.rangeMin = min_;
        in.rangeScale = span != 0.f ? 1.f / span : 0.f;
        in.pointSize = pointSize_;
        in.round = round_;
        splatter_->draw(in, projection * view);
        return;
    }
    program_->use();
    program_->set("uViewProjection", Eigen::Matrix4f(projection * view));
    program_->set("uMode", static_cast<int>(mode));
    program_->set("uColor", uniformColor_);
    program_->set("uNanColor", nanColor_);
    program_->set("uRange", Eigen::Vector2f(min_, span != 0.f ? 1.f / span : 0.f));
    program_->set("uPointSize", pointSize_);
    program_->set("uRound", round_ ? 1 : 0);
    program_->set("uColormap", 0);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_1D, lutTexture_);
    glEnable(GL_PROGRAM_POINT_SIZE);
    glEnable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    glBindVertexArray(vao_);
    auto toggle = [](GLuint index, bool on) {
        if (on) {
            glEnableVertexAttribArray(index);
        } else {
            glDisableVertexAttribArray(index);
        }
    };
    toggle(1, mode == PointColoring::Scalar);
    toggle(2, mode == PointColoring::Rgb);
    toggle(3, hasMask_);
    if (mode != PointColoring::Scalar) glVertexAttrib1f(1, 0.f);
    if (mode != PointColoring::Rgb) glVertexAttrib3f(2, 0.f, 0.f, 0.f);
    if (!hasMask_) glVertexAttrib1f(3, 1.f);
    glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(count_));
    glBindVertexArray(0);
    glBindTexture(GL_TEXTURE_1D, 0);
}

}  // namespace proreff
