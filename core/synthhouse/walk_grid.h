#pragma once
// WalkGrid: where a robot of a given radius can stand on one level of a scene (an occupancy grid
// of the floor with every obstacle grown by the radius, stair openings blocked), with straight
// walkability tests, connected components and shortest grid paths.
#include <Eigen/Core>
#include <functional>
#include <vector>

#include "core/synthhouse/scene.h"

namespace proreff {

class WalkGrid {
  public:
    /// Obstacles: every part of the level's objects (floors and ceilings aside) reaching into
    /// [floor + 0.03, floor + 1.8] m, walls included, plus the level's floor holes.
    WalkGrid(const Scene& scene, int level, double radius, double cell = 0.05);

    /// Cell index of a point, -1 outside the grid.
    int cellOf(const Eigen::Vector2d& p) const;
    Eigen::Vector2d cellCenter(int cell) const;
    bool freeCell(int cell) const { return cell >= 0 && !blocked_[static_cast<size_t>(cell)]; }
    bool free(const Eigen::Vector2d& p) const { return freeCell(cellOf(p)); }
    /// Every point of the straight segment is free (sampled at a quarter cell).
    bool segmentFree(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const;
    /// Component label per cell (8-connected free cells), -1 for blocked cells.
    const std::vector<int>& components() const;
    int componentOf(const Eigen::Vector2d& p) const;
    /// Shortest 8-connected grid path from `from` to the first cell where `goal` holds (cell
    /// centres, from first); empty when none is reachable.
    std::vector<Eigen::Vector2d> path(const Eigen::Vector2d& from,
                                      const std::function<bool(int)>& goal) const;
    int cellCount() const { return nx_ * ny_; }
    double cell() const { return cell_; }

  private:
    double cell_;
    int nx_ = 0, ny_ = 0;
    std::vector<char> blocked_;
    mutable std::vector<int> labels_;
};

}  // namespace proreff
