#pragma once
// PointPositions: one cloud's positions on the GPU, uploaded once and shared by every
// PointRenderer that draws the cloud (renderer/point_renderer.h), with the CPU copy the software
// splatter reads. The quantities drawn over it hold only their values (the structure of
// Polyscope's point clouds). A current GlContext must outlive it.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace proreff {

class PointPositions {
  public:
    PointPositions();
    ~PointPositions();
    PointPositions(const PointPositions&) = delete;
    PointPositions& operator=(const PointPositions&) = delete;

    /// Uploads `positions` (replacing the last ones); version() changes.
    void set(std::vector<Eigen::Vector3f> positions);
    const std::vector<Eigen::Vector3f>& positions() const { return positions_; }
    size_t size() const { return positions_.size(); }
    /// The GL buffer holding them (3 floats a point).
    unsigned buffer() const { return vbo_; }
    /// Changes with every set(); 0 before the first.
    uint64_t version() const { return version_; }
    /// How often they went to the GPU (tests: once per set, whatever draws them).
    int uploads() const { return uploads_; }

  private:
    std::vector<Eigen::Vector3f> positions_;
    unsigned vbo_ = 0;
    uint64_t version_ = 0;
    int uploads_ = 0;
};

}  // namespace proreff
