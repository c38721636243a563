// proreff bench render: rig images (RGB + depth + instance + readback) of a synthetic house of a
// few thousand boxes, and one frame of 1,000,000 points at 1280x720. Prints one JSON line.
#include <fmt/core.h>
#include <sys/resource.h>

#include <chrono>
#include <nlohmann/json.hpp>
#include <random>

#include "app/bench.h"
#include "app/option_checks.h"
#include "core/geometry/camera.h"
#include "core/geometry/mesh.h"
#include "core/geometry/view_math.h"
#include "renderer/gl_context.h"
#include "renderer/point_renderer.h"
#include "renderer/render_target.h"
#include "renderer/scene_renderer.h"

namespace proreff::app {
namespace {

constexpr float kHouseX = 24.f, kHouseY = 16.f, kFloorHeight = 3.f;

// Two floors of 4 x 4 rooms: floors, walls with door gaps, furniture and small objects.
TriangleMesh syntheticHouse(int& boxes) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> unit(0.f, 1.f);
    TriangleMesh m;
    uint32_t id = 1;
    boxes = 0;
    auto box = [&](Eigen::Vector3f c, Eigen::Vector3f h, float yaw, Eigen::Vector3f col) {
        m.addBox(c, h, yaw, col, id++ % 65535 + 1);
        ++boxes;
    };
    const float roomX = kHouseX / 4, roomY = kHouseY / 4;
    for (int floor = 0; floor < 2; ++floor) {
        const float z0 = floor * kFloorHeight;
        for (int i = 0; i < 4; ++i) {
            for (int j = 0; j < 4; ++j) {
                const Eigen::Vector3f c0(roomX * (i + 0.5f), roomY * (j + 0.5f), z0);
                box(c0 + Eigen::Vector3f(0, 0, -0.05f), {roomX / 2, roomY / 2, 0.05f}, 0,
                    {0.6f, 0.55f, 0.5f});
                // Two wall halves per side leave a door gap in the middle.
                for (float s : {-1.f, 1.f}) {
                    const float wx = (roomX / 2 - 0.5f) / 2, wy = (roomY / 2 - 0.5f) / 2;
                    box(c0 + Eigen::Vector3f(s * (roomX / 4 + 0.25f), roomY / 2, 1.25f),
                        {wx, 0.05f, 1.25f}, 0, {0.85f, 0.85f, 0.8f});
                    box(c0 + Eigen::Vector3f(roomX / 2, s * (roomY / 4 + 0.25f), 1.25f),
                        {0.05f, wy, 1.25f}, 0, {0.8f, 0.82f, 0.85f});
                }
                for (int k = 0; k < 70; ++k) {
                    const Eigen::Vector3f h(0.1f + 0.5f * unit(rng), 0.1f + 0.5f * unit(rng),
                                            0.05f + 0.5f * unit(rng));
                    const Eigen::Vector3f p(c0.x() + (unit(rng) - 0.5f) * (roomX - 1.5f),
                                            c0.y() + (unit(rng) - 0.5f) * (roomY - 1.5f),
                                            z0 + h.z());
                    box(p, h, 3.f * unit(rng), {unit(rng), unit(rng), unit(rng)});
                    if (k % 3 == 0) {  // a small object on top
                        const Eigen::Vector3f s(0.05f + 0.05f * unit(rng), 0.05f, 0.08f);
                        box(p + Eigen::Vector3f(0, 0, h.z() + s.z()), s, unit(rng),
                            {unit(rng), unit(rng), unit(rng)});
                    }
                }
            }
        }
    }
    return m;
}

double cpuMs() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return (u.ru_utime.tv_sec + u.ru_stime.tv_sec) * 1e3 +
           (u.ru_utime.tv_usec + u.ru_stime.tv_usec) / 1e3;
}

double msSince(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

struct Options {
    int width = 320, height = 256, images = 54, points = 1000000;
    std::string backend = "osmesa";
};

void run(const Options& o) {
    auto ctx = createContext(o.backend, 64, 64);
    int boxes = 0;
    const TriangleMesh house = syntheticHouse(boxes);
    SceneRenderer scene;
    scene.upload(house);
    Intrinsics k{o.width, o.height, 0.5 * o.width, 0.5 * o.width, 0.5 * o.width, 0.5 * o.height};
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> ux(1.0, kHouseX - 1.0), uy(1.0, kHouseY - 1.0);
    std::vector<CameraView> cams;
    while (static_cast<int>(cams.size()) < o.images) {  // viewpoints of 18 rig images each
        const Eigen::Vector3d pos(ux(rng), uy(rng), (cams.size() / 18 % 2) * kFloorHeight + 1.5);
        for (int e = -1; e <= 1 && static_cast<int>(cams.size()) < o.images; ++e) {
            for (int h = 0; h < 6 && static_cast<int>(cams.size()) < o.images; ++h) {
                cams.push_back({k, lookPose(pos, h * M_PI / 3, e * 0.52)});
            }
        }
    }
    scene.render(cams[0]);  // warm-up: shader compilation, framebuffer allocation
    double readbackMs = 0, hitShare = 0;
    const auto t0 = std::chrono::steady_clock::now();
    const double r0 = cpuMs();
    for (const auto& cam : cams) {
        const RigImages img = scene.render(cam);
        readbackMs += scene.lastTimings().readbackMs;
        hitShare += cv::countNonZero(img.instance) / static_cast<double>(img.instance.total());
    }
    const double totalMs = msSince(t0);
    const double totalCpuMs = cpuMs() - r0;

    // One studio frame of a large point cloud.
    std::uniform_real_distribution<float> px(0.f, kHouseX), py(0.f, kHouseY), pz(0.f, 6.f);
    std::vector<Eigen::Vector3f> pts(static_cast<size_t>(o.points));
    std::vector<float> values(pts.size());
    for (size_t i = 0; i < pts.size(); ++i) {
        pts[i] = {px(rng), py(rng), pz(rng)};
        values[i] = pts[i].z() / 6.f;
    }
    PointRenderer cloud;
    cloud.setPositions(pts);
    cloud.setScalars(values);
    cloud.setPointSize(2.f);
    RenderTarget target(1280, 720);
    OrbitCamera orbit;
    orbit.frame({0, 0, 0}, {kHouseX, kHouseY, 6.f});
    auto frame = [&] {
        target.bind();
        clearBound({1.f, 1.f, 1.f});
        cloud.draw(orbit.view(), orbit.projection(1280.f / 720.f));
        ctx->swapBuffers();  // glFinish offscreen
    };
    frame();
    constexpr int kFrames = 5;
    const auto p0 = std::chrono::steady_clock::now();
    const double c0 = cpuMs();
    for (int i = 0; i < kFrames; ++i) {
        orbit.orbit(0.05f, 0.f);
        frame();
    }
    const double pointsMs = msSince(p0) / kFrames;
    const double pointsCpuMs = (cpuMs() - c0) / kFrames;
    const auto s0 = std::chrono::steady_clock::now();
    cloud.setScalars(values);
    const double scalarUploadMs = msSince(s0);

    nlohmann::json j;
    j["bench"] = "render";
    j["backend"] = ctx->name();
    j["renderer"] = ctx->description();
    j["width"] = o.width;
    j["height"] = o.height;
    j["images"] = o.images;
    j["boxes"] = boxes;
    j["triangles"] = scene.triangleCount();
    j["images_per_s"] = o.images / (totalMs / 1000.0);
    j["ms_per_image"] = totalMs / o.images;
    j["cpu_ms_per_image"] = totalCpuMs / o.images;
    j["readback_ms"] = readbackMs / o.images;
    j["hit_share"] = hitShare / o.images;
    j["points"] = o.points;
    j["points_frame_ms"] = pointsMs;
    j["points_frame_cpu_ms"] = pointsCpuMs;
    j["scalar_upload_ms"] = scalarUploadMs;
    fmt::print("{}\n", j.dump());
}

void setup(CLI::App& bench) {
    auto* cmd = bench.add_subcommand("render", "Rig images of a synthetic house; 1M-point frame");
    auto o = std::make_shared<Options>();
    addInt(*cmd, "--width", o->width, 1, 8192, "Image width");
    addInt(*cmd, "--height", o->height, 1, 8192, "Image height");
    addInt(*cmd, "--images", o->images, 1, 100000, "Rig images to render");
    addInt(*cmd, "--points", o->points, 1, 50000000, "Points of the point frame");
    addChoice(*cmd, "--backend", o->backend, knownContextBackends(),
              "GL backend: auto, glfw, osmesa");
    cmd->callback([o] { run(*o); });
}

}  // namespace
PROREFF_BENCH(render, setup);
}  // namespace proreff::app
