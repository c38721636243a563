#include "renderer/line_renderer.h"

#include <algorithm>

#include "renderer/gl_api.h"
#include "renderer/shader_program.h"

namespace proreff {

namespace {

struct LineVertex {
    float position[3];
    float color[3];
};

struct MarkerVertex {
    float position[3];
    float color[3];
    float size;
    float shape;
};

void attrib(GLuint index, int size, GLsizei stride, size_t offset) {
    glEnableVertexAttribArray(index);
    glVertexAttribPointer(index, size, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offset));
}

}  // namespace

LineRenderer::LineRenderer()
    : lines_(std::make_unique<ShaderProgram>("lines_vert.glsl", "lines_frag.glsl")),
      markerProgram_(std::make_unique<ShaderProgram>("markers_vert.glsl", "markers_frag.glsl")) {
    glGenVertexArrays(1, &lineVao_);
    glGenBuffers(1, &lineVbo_);
    glBindVertexArray(lineVao_);
    glBindBuffer(GL_ARRAY_BUFFER, lineVbo_);
    constexpr auto ls = static_cast<GLsizei>(sizeof(LineVertex));
    attrib(0, 3, ls, offsetof(LineVertex, position));
    attrib(1, 3, ls, offsetof(LineVertex, color));

    glGenVertexArrays(1, &markerVao_);
    glGenBuffers(1, &markerVbo_);
    glBindVertexArray(markerVao_);
    glBindBuffer(GL_ARRAY_BUFFER, markerVbo_);
    constexpr auto ms = static_cast<GLsizei>(sizeof(MarkerVertex));
    attrib(0, 3, ms, offsetof(MarkerVertex, position));
    attrib(1, 3, ms, offsetof(MarkerVertex, color));
    attrib(2, 1, ms, offsetof(MarkerVertex, size));
    attrib(3, 1, ms, offsetof(MarkerVertex, shape));
    glBindVertexArray(0);
}

LineRenderer::~LineRenderer() {
    if (!glDeleteBuffers) return;
    glDeleteBuffers(1, &lineVbo_);
    glDeleteBuffers(1, &markerVbo_);
    glDeleteVertexArrays(1, &lineVao_);
    glDeleteVertexArrays(1, &markerVao_);
}

void LineRenderer::setSegments(const std::vector<LineSegment>& segments) {
    std::vector<LineVertex> v;
    v.reserve(segments.size() * 2);
    for (const auto& s : segments) {
        v.push_back({{s.a.x(), s.a.y(), s.a.z()}, {s.color.x(), s.color.y(), s.color.z()}});
        v.push_back({{s.b.x(), s.b.y(), s.b.z()}, {s.color.x(), s.color.y(), s.color.z()}});
    }
    glBindBuffer(GL_ARRAY_BUFFER, lineVbo_);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(v.size() * sizeof(LineVertex)), v.data(),
                 GL_DYNAMIC_DRAW);
    segments_ = segments.size();
}

void LineRenderer::setMarkers(const std::vector<Marker>& markers) {
    std::vector<MarkerVertex> v;
    v.reserve(markers.size());
    for (const auto& m : markers) {
        v.push_back({{m.position.x(), m.position.y(), m.position.z()},
                     {m.color.x(), m.color.y(), m.color.z()},
                     m.sizePx,
                     m.shape == MarkerShape::Square ? 1.f : 0.f});
    }
    glBindBuffer(GL_ARRAY_BUFFER, markerVbo_);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(v.size() * sizeof(MarkerVertex)),
                 v.data(), GL_DYNAMIC_DRAW);
    markers_ = markers.size();
}

void LineRenderer::draw(const Eigen::Matrix4f& view, const Eigen::Matrix4f& projection) {
    const Eigen::Matrix4f vp = projection * view;
    glEnable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    if (segments_ > 0) {
        GLint range[2] = {1, 1};
        glGetIntegerv(GL_ALIASED_LINE_WIDTH_RANGE, range);
        glLineWidth(std::clamp(lineWidth_, 1.f, static_cast<float>(std::max(range[1], 1))));
        lines_->use();
        lines_->set("uViewProjection", vp);
        glBindVertexArray(lineVao_);
        glDrawArrays(GL_LINES, 0, static_cast<GLsizei>(2 * segments_));
        glLineWidth(1.f);
    }
    if (markers_ > 0) {
        glEnable(GL_PROGRAM_POINT_SIZE);
        markerProgram_->use();
        markerProgram_->set("uViewProjection", vp);
        glBindVertexArray(markerVao_);
        glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(markers_));
    }
    glBindVertexArray(0);
}

}  // namespace proreff
