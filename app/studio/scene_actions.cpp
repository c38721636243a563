#include "app/studio/scene_actions.h"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>

#include "app/studio/studio.h"
#include "core/errors.h"
#include "core/geometry/picking.h"

namespace proreff::app {

void setFloor(Studio& s, int floor) {
    const int floors = s.data().floorCount();
    if (floor < -1 || floor >= floors)
        throw UsageError(fmt::format("floor {} out of range: the scan has {} (0..{}, or all)",
                                     floor, floors, floors - 1));
    s.state().floor = floor;
}

void setLayer(Studio& s, const std::string& name, bool on) {
    bool* layer = layerByName(s.state().layers, name);
    if (!layer) {
        std::string known;
        for (const auto& n : layerNames()) known += (known.empty() ? "" : ", ") + n;
        throw UsageError(fmt::format("unknown layer '{}' (known: {})", name, known));
    }
    *layer = on;
}

void setCeilingCut(Studio& s, bool on, float height) {
    if (!(height > 0.f)) throw UsageError("cut height must be positive");
    s.state().cutCeiling = on;
    s.state().cutHeight = height;
}

void setCamera(Studio& s, float yaw, float pitch, float distance) {
    if (!(distance > 0.f)) throw UsageError("camera distance must be positive");
    OrbitCamera& c = s.state().camera;
    c.yaw = yaw;
    c.pitch = std::clamp(pitch, -1.55f, 1.55f);
    c.distance = std::max(distance, 0.01f);
}

void flyTo(Studio& s, const std::string& viewpoint) {
    const SceneData& d = s.data();
    const int i = d.viewpointIndex(viewpoint);
    if (i < 0) throw UsageError(fmt::format("scan {} has no viewpoint '{}'", d.scan, viewpoint));
    OrbitCamera& c = s.state().camera;
    c.target = d.viewpoints[size_t(i)].position().cast<float>();
    c.distance = 5.f;
    c.pitch = std::max(c.pitch, 0.7f);
}

void frameAll(Studio& s) {
    const SceneData& d = s.data();
    const std::vector<uint8_t>& visible = s.visibility();
    Eigen::Vector3f lo = Eigen::Vector3f::Constant(INFINITY), hi = -lo;
    for (size_t i = 0; i < d.positions.size(); ++i) {
        if (i < visible.size() && !visible[i]) continue;
        lo = lo.cwiseMin(d.positions[i]);
        hi = hi.cwiseMax(d.positions[i]);
    }
    if (!(lo.array() <= hi.array()).all())
        for (const auto& p : d.mesh.positions) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    if (!(lo.array() <= hi.array()).all()) return;
    const Viewport vp = s.viewports().front();  // every view of a mode has the same size
    OrbitCamera& c = s.state().camera;
    c.frame(lo, hi, float(vp.width) / float(std::max(1, vp.height)));
    c.yaw = -1.1f;
    c.pitch = 1.0f;
}

void setPointSize(Studio& s, float pixels) {
    s.state().pointSize = std::clamp(pixels, 1.f, 32.f);
}

std::optional<Eigen::Vector2f> pointPixel(const Studio& s, size_t index) {
    const auto& positions = s.data().positions;
    if (index >= positions.size()) return std::nullopt;
    const Viewport vp = s.viewports().front();
    const OrbitCamera& c = s.state().camera;
    const Eigen::Matrix4f vpm = c.projection(float(vp.width) / float(vp.height)) * c.view();
    const auto w = windowPosition(positions[index], vpm, vp.width, vp.height);
    if (!w || w->x < 0 || w->y < 0 || w->x >= float(vp.width) || w->y >= float(vp.height))
        return std::nullopt;
    return Eigen::Vector2f(w->x + float(vp.x), w->y);
}

}  // namespace proreff::app
