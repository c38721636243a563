#include "core/synthhouse/object_shapes.h"

#include <algorithm>
#include <cmath>

namespace proreff {

namespace {

class Builder {
  public:
    Builder(SceneObject& o, const Eigen::Vector3d& base, const Eigen::Vector2d& f,
            const Eigen::Vector3f& color)
        : o_(o), base_(base), f_(f), u_(f.y(), -f.x()), color_(color) {}

    /// A part given in the object's frame: a across (u), b along facing, z up from the base.
    void part(double a0, double a1, double b0, double b1, double z0, double z1,
              bool cylinder = false, float shade = 1.f) {
        Part p;
        p.box = worldBox(a0, a1, b0, b1, z0, z1);
        p.cylinder = cylinder;
        p.color = (color_ * shade).cwiseMin(1.f);
        o_.parts.push_back(p);
    }
    void surface(double a0, double a1, double b0, double b1, double z, double clearance = 1e9) {
        const auto b = worldBox(a0, a1, b0, b1, z, z);
        Surface s;
        s.rect = {b.min().x(), b.min().y(), b.max().x(), b.max().y()};
        s.z = b.min().z();
        s.facing = f_;
        s.clearance = clearance;
        o_.surfaces.push_back(s);
    }

  private:
    Eigen::AlignedBox3d worldBox(double a0, double a1, double b0, double b1, double z0,
                                 double z1) const {
        Eigen::AlignedBox3d out;
        for (double a : {a0, a1})
            for (double b : {b0, b1}) {
                const Eigen::Vector2d p = base_.head<2>() + u_ * a + f_ * b;
                out.extend(Eigen::Vector3d(p.x(), p.y(), base_.z() + z0));
                out.extend(Eigen::Vector3d(p.x(), p.y(), base_.z() + z1));
            }
        return out;
    }

    SceneObject& o_;
    Eigen::Vector3d base_;
    Eigen::Vector2d f_, u_;
    Eigen::Vector3f color_;
};

}  // namespace

Rect footprintOf(const Eigen::Vector2d& c, const Eigen::Vector3d& size, const Eigen::Vector2d& f) {
    const bool alongX = std::abs(f.x()) > 0.5;  // depth runs along x
    const double hx = 0.5 * (alongX ? size.y() : size.x());
    const double hy = 0.5 * (alongX ? size.x() : size.y());
    return {c.x() - hx, c.y() - hy, c.x() + hx, c.y() + hy};
}

SceneObject shapeObject(int category, const Eigen::Vector3d& size, const Eigen::Vector3d& base,
                        const Eigen::Vector2d& facing, const Eigen::Vector3f& color) {
    SceneObject o;
    o.category = category;
    o.facing = facing;
    o.size = size;
    const double w = size.x(), d = size.y(), h = size.z();
    const double a0 = -w / 2, a1 = w / 2, b0 = -d / 2, b1 = d / 2;
    Builder b(o, base, facing, color);
    const Shape shape = synthCatalogue().categories[static_cast<size_t>(category)].shape;
    switch (shape) {
        case Shape::Box:
            b.part(a0, a1, b0, b1, 0, h);
            b.surface(a0, a1, b0, b1, h);
            break;
        case Shape::Cylinder:
            b.part(a0, a1, b0, b1, 0, h, true);
            break;
        case Shape::Sofa: {
            const double seat = std::min(0.42, 0.55 * h), back = std::min(0.2, 0.3 * d);
            const double arm = std::min(0.15, 0.15 * w);
            b.part(a0, a1, b0 + back, b1, 0, seat);
            b.part(a0, a1, b0, b0 + back, 0, h, false, 0.9f);
            b.part(a0, a0 + arm, b0 + back, b1, seat, seat + 0.2, false, 0.9f);
            b.part(a1 - arm, a1, b0 + back, b1, seat, seat + 0.2, false, 0.9f);
            b.surface(a0 + arm, a1 - arm, b0 + back, b1, seat);
            break;
        }
        case Shape::Bed:
            b.part(a0, a1, b0 + 0.08, b1, 0, h);
            b.part(a0, a1, b0, b0 + 0.08, 0, h + 0.45, false, 0.6f);
            b.surface(a0, a1, b0 + 0.08, b1, h);
            break;
        case Shape::Chair: {
            const double seat = 0.45;
            b.part(a0, a1, b0, b1, seat - 0.05, seat);
            for (double a : {a0, a1 - 0.04})
                for (double bb : {b0, b1 - 0.04})
                    b.part(a, a + 0.04, bb, bb + 0.04, 0, seat - 0.05);
            b.part(a0, a1, b0, b0 + 0.05, seat, h, false, 0.9f);
            break;
        }
        case Shape::Table: {
            b.part(a0, a1, b0, b1, h - 0.04, h);
            for (double a : {a0 + 0.03, a1 - 0.08})
                for (double bb : {b0 + 0.03, b1 - 0.08})
                    b.part(a, a + 0.05, bb, bb + 0.05, 0, h - 0.04, false, 0.8f);
            b.surface(a0, a1, b0, b1, h);
            break;
        }
        case Shape::Shelf: {
            const double t = 0.02;
            b.part(a0, a1, b0, b0 + t, 0, h, false, 0.85f);
            b.part(a0, a0 + t, b0, b1, 0, h);
            b.part(a1 - t, a1, b0, b1, 0, h);
            const int boards = std::max(1, static_cast<int>(std::lround(h / 0.38)));
            const double gap = h / boards;
            for (int i = 0; i < boards; ++i) {
                const double z = i * gap;
                b.part(a0 + t, a1 - t, b0 + t, b1, z, z + t);
                b.surface(a0 + t, a1 - t, b0 + t, b1, z + t, gap - 2 * t);
            }
            b.part(a0, a1, b0, b1, h - t, h);
            b.surface(a0, a1, b0, b1, h);
            break;
        }
        case Shape::Toilet:
            b.part(a0, a1, b0 + 0.2, b1, 0, 0.42);
            b.part(a0, a1, b0, b0 + 0.2, 0, h, false, 0.95f);
            break;
        case Shape::Lamp:
            b.part(-0.15 * w, 0.15 * w, -0.15 * d, 0.15 * d, 0, 0.6 * h, true, 0.6f);
            b.part(a0, a1, b0, b1, 0.6 * h, h, true);
            break;
        case Shape::Plant:
            b.part(-0.35 * w, 0.35 * w, -0.35 * d, 0.35 * d, 0, 0.35 * h, true, 0.5f);
            b.part(a0, a1, b0, b1, 0.35 * h, h, true);
            break;
        case Shape::Monitor: {
            const double sd = std::min(0.05, d / 3);
            b.part(-0.2 * w, 0.2 * w, b0, b1, 0, 0.02, false, 0.8f);
            b.part(-0.03, 0.03, -0.02, 0.02, 0.02, 0.3 * h, false, 0.8f);
            b.part(a0, a1, -sd, sd * 0.4, 0.25 * h, h);
            break;
        }
        case Shape::Laptop:
            b.part(a0, a1, b0, b1, 0, 0.02, false, 1.1f);
            b.part(a0, a1, b0, b0 + 0.012, 0.02, h, false, 0.4f);
            break;
    }
    return o;
}

}  // namespace proreff
