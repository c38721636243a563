#include "renderer/point_positions.h"

#include "renderer/gl_api.h"

namespace proreff {

namespace {
uint64_t nextVersion() {
    static uint64_t v = 0;
    return ++v;
}
}  // namespace

PointPositions::PointPositions() {
    glGenBuffers(1, &vbo_);
}

PointPositions::~PointPositions() {
    if (glDeleteBuffers) glDeleteBuffers(1, &vbo_);
}

void PointPositions::set(std::vector<Eigen::Vector3f> positions) {
    positions_ = std::move(positions);
    static_assert(sizeof(Eigen::Vector3f) == 3 * sizeof(float));
    glBindBuffer(GL_ARRAY_BUFFER, vbo_);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(positions_.size() * sizeof(float) * 3),
                 positions_.data(), GL_STATIC_DRAW);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    version_ = nextVersion();
    ++uploads_;
}

}  // namespace proreff
