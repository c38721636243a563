#pragma once
// The intermediate model of a SynthHouse building while it is generated: typed rooms, doors,
// stair flights and objects made of axis-aligned parts. generateBuilding turns it into a
// SynthBuilding (House + TriangleMesh + viewpoints).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace proreff {

/// An axis-aligned rectangle in the xy plane.
struct Rect {
    double x0 = 0, y0 = 0, x1 = 0, y1 = 0;

    double width() const { return x1 - x0; }
    double depth() const { return y1 - y0; }
    double area() const { return width() * depth(); }
    Eigen::Vector2d center() const { return {0.5 * (x0 + x1), 0.5 * (y0 + y1)}; }
    bool contains(const Eigen::Vector2d& p, double margin = 0) const {
        return p.x() >= x0 + margin && p.x() <= x1 - margin && p.y() >= y0 + margin &&
               p.y() <= y1 - margin;
    }
    /// True when the interiors overlap after growing this rectangle by `gap`.
    bool overlaps(const Rect& o, double gap = 0) const {
        return x0 - gap < o.x1 && o.x0 < x1 + gap && y0 - gap < o.y1 && o.y0 < y1 + gap;
    }
    Rect grown(double g) const { return {x0 - g, y0 - g, x1 + g, y1 + g}; }
};

/// The parts of `r` not covered by `hole` (0 to 4 rectangles).
std::vector<Rect> subtractRect(const Rect& r, const Rect& hole);

struct Part {
    Eigen::AlignedBox3d box;
    bool cylinder = false;  ///< drawn as a vertical cylinder inscribed in the box
    Eigen::Vector3f color{0.5f, 0.5f, 0.5f};
};

/// A flat area on which small objects can rest.
struct Surface {
    Rect rect;
    double z = 0;
    Eigen::Vector2d facing{0, 1};  ///< from the back edge (its wall) towards the front
    double clearance = 1e9;        ///< free height above it (shelf boards)
    std::vector<Rect> used;        ///< footprints already resting on it
};

struct SceneObject {
    int category = -1;
    int room = -1;  ///< index into Scene::rooms
    int level = 0;
    int support = -1;  ///< the scene object it rests on (a room's floor for furniture), -1 none
    std::vector<Part> parts;
    Eigen::Vector2d facing{0, 1};                    ///< unit xy direction its front looks to
    Eigen::Vector3d size = Eigen::Vector3d::Zero();  ///< width (across facing), depth, height
    std::vector<Surface> surfaces;

    Eigen::AlignedBox3d bounds() const;
    Rect footprint() const;
};

struct SceneRoom {
    std::string code;
    int level = 0;
    Rect rect;
    int floorObject = -1;  ///< its floor slab object, once built
};

struct Door {
    int level = 0;
    bool alongY = false;    ///< the wall runs along y (x = coord)
    double coord = 0;       ///< x (alongY) or y of the wall line
    double lo = 0, hi = 0;  ///< the opening along the line
    double top = 2.1;       ///< height of the opening above the floor
    bool frame = true;      ///< false: an open archway
    int roomA = -1, roomB = -1;
};

/// A straight flight of steps from one level to the next.
struct StairFlight {
    int fromLevel = 0;
    int room = -1;            ///< the stairwell room on fromLevel
    Rect lane;                ///< the run of the steps (excluding the landings)
    bool upPositiveX = true;  ///< the steps rise towards +x
    int rises = 16;
    double rise = 0.175;
};

struct Scene {
    double width = 0, depth = 0;  ///< footprint [0, width] x [0, depth]
    double ceiling = 2.6;         ///< ceiling height above each floor
    double levelHeight = 2.8;     ///< floor-to-floor height
    int levels = 1;
    std::vector<SceneRoom> rooms;
    std::vector<Door> doors;
    std::vector<StairFlight> flights;
    std::vector<std::vector<Rect>> holes;   ///< per level: openings in the floor slab
    std::vector<Eigen::Vector2d> landings;  ///< per level: the stair landing point (multi-floor)
    std::vector<SceneObject> objects;

    double floorZ(int level) const { return level * levelHeight; }
    /// Adds an object and returns its index.
    int add(SceneObject o);
};

}  // namespace proreff
