#include "golden_scenes.h"

#include <cmath>

#include "core/geometry/view_math.h"
#include "renderer/line_renderer.h"
#include "renderer/render_target.h"
#include "test_scenes.h"

namespace proreff::test {

namespace {

OrbitCamera overview() {
    OrbitCamera cam;
    cam.target = {0, 0, 0.5f};
    cam.distance = 7.f;
    cam.yaw = -0.9f;
    cam.pitch = 0.7f;
    return cam;
}

}  // namespace

RigImages renderBoxScene() {
    SceneRenderer r;
    r.upload(boxScene());
    return r.render(testCamera());
}

cv::Mat renderPointCloud(PointPath path) {
    std::vector<Eigen::Vector3f> pts;
    std::vector<float> values;
    for (int i = 0; i < 60; ++i) {
        for (int j = 0; j < 30; ++j) {
            const float a = static_cast<float>(i) / 60.f * 6.2832f;
            const float b = static_cast<float>(j) / 29.f * 3.1416f;
            const Eigen::Vector3f p(2.f * std::sin(b) * std::cos(a),
                                    2.f * std::sin(b) * std::sin(a), 0.5f + 2.f * std::cos(b));
            pts.push_back(p);
            values.push_back(p.z());
        }
    }
    PointRenderer points;
    points.setPath(path);
    points.setPositions(pts);
    points.setScalars(values);
    points.fitRangeToScalars();
    points.setColormap("viridis");
    points.setPointSize(3.f);
    RenderTarget target(160, 128);
    target.bind();
    clearBound({1.f, 1.f, 1.f});
    const OrbitCamera cam = overview();
    points.draw(cam.view(), cam.projection(160.f / 128.f));
    return target.readRgb();
}

cv::Mat renderGraph() {
    std::vector<LineSegment> edges;
    std::vector<Marker> nodes;
    for (int i = 0; i < 4; ++i) {
        for (int j = 0; j < 4; ++j) {
            const Eigen::Vector3f p(1.2f * (i - 1.5f), 1.2f * (j - 1.5f), 0.2f * (i + j) / 3.f);
            nodes.push_back({p,
                             {0.1f, 0.4f, 0.9f},
                             9.f,
                             (i + j) % 2 ? MarkerShape::Square : MarkerShape::Sphere});
            if (i < 3) {
                edges.push_back({p, p + Eigen::Vector3f(1.2f, 0, 0.2f / 3.f), {0.9f, 0.3f, 0.1f}});
            }
            if (j < 3) {
                edges.push_back({p, p + Eigen::Vector3f(0, 1.2f, 0.2f / 3.f), {0.2f, 0.7f, 0.2f}});
            }
        }
    }
    LineRenderer lines;
    lines.setSegments(edges);
    lines.setMarkers(nodes);
    lines.setLineWidth(2.f);
    RenderTarget target(160, 128);
    target.bind();
    clearBound({1.f, 1.f, 1.f});
    const OrbitCamera cam = overview();
    lines.draw(cam.view(), cam.projection(160.f / 128.f));
    return target.readRgb();
}

}  // namespace proreff::test
