// proreff bench frame: the studio's scene frame (SceneView: clear, points through the colour
// map, overlays) with N points on an offscreen context at WIDTHxHEIGHT, the camera turning a
// little every frame. Prints one JSON line: median and 90th-percentile frame time (wall and
// process CPU time, which stays fair on a busy machine).
#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <nlohmann/json.hpp>
#include <random>

#include "app/bench.h"
#include "app/option_checks.h"
#include "app/studio/scene_view.h"
#include "renderer/gl_context.h"
#include "renderer/render_target.h"

namespace proreff::app {
namespace {

struct Options {
    int points = 1000000, width = 1280, height = 720, frames = 20;
    std::string backend = "osmesa";
};

/// Points on the floors, walls and furniture tops of a 24 x 16 m two-floor house.
std::vector<Eigen::Vector3f> housePoints(size_t n) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(0.f, 1.f);
    std::vector<Eigen::Vector3f> out(n);
    for (auto& p : out) {
        const float floorZ = u(rng) < 0.5f ? 0.f : 3.f, kind = u(rng);
        if (kind < 0.5f) {
            p = {24.f * u(rng), 16.f * u(rng), floorZ};
        } else if (kind < 0.8f) {
            const float wall = 6.f * float(int(u(rng) * 5));
            p = {wall, 16.f * u(rng), floorZ + 2.5f * u(rng)};
        } else {
            p = {24.f * u(rng), 16.f * u(rng), floorZ + 0.4f + 0.6f * u(rng)};
        }
    }
    return out;
}

double percentile(std::vector<double> v, double q) {
    std::sort(v.begin(), v.end());
    return v[std::min(v.size() - 1, size_t(q * double(v.size() - 1) + 0.5))];
}

void run(const Options& o) {
    auto ctx = createContext(o.backend, o.width, o.height);
    const auto positions = housePoints(size_t(o.points));
    std::vector<float> scalars(positions.size());
    for (size_t i = 0; i < scalars.size(); ++i) scalars[i] = positions[i].z() / 6.f;
    SceneView view;
    view.setPoints(positions);
    PointQuantity height("height");
    height.setScalars(scalars);
    std::vector<LineSegment> graph;
    for (int i = 0; i < 60; ++i)
        graph.push_back({{float(i % 12) * 2.f, float(i / 12) * 3.f, 1.5f},
                         {float(i % 12) * 2.f + 2.f, float(i / 12) * 3.f, 1.5f},
                         {0.3f, 0.6f, 1.f}});
    view.setGraph(graph, {});
    Layers layers;
    layers.graph = true;
    OrbitCamera cam;
    cam.frame({0, 0, 0}, {24, 16, 6});
    auto frame = [&] {
        bindDefaultFramebuffer(o.width, o.height);
        clearBound({0.12f, 0.12f, 0.14f});
        view.draw({0, 0, o.width, o.height}, cam, layers, &height, {}, 0, 2.f);
        ctx->swapBuffers();
    };
    frame();  // warm-up: shaders, splat buffers
    std::vector<double> ms, cpuMs;
    for (int i = 0; i < o.frames; ++i) {
        cam.orbit(0.03f, 0.f);
        const auto t0 = std::chrono::steady_clock::now();
        const double c0 = cpuSeconds();
        frame();
        ms.push_back(secondsSince(t0) * 1e3);
        cpuMs.push_back((cpuSeconds() - c0) * 1e3);
    }
    nlohmann::json j;
    j["bench"] = "frame";
    j["backend"] = ctx->name();
    j["renderer"] = ctx->description();
    j["points"] = o.points;
    j["width"] = o.width;
    j["height"] = o.height;
    j["frames"] = o.frames;
    j["path"] = height.gpu()->activePath() == PointPath::CpuSplat ? "cpu-splat" : "gl-points";
    j["median_ms"] = percentile(ms, 0.5);
    j["p90_ms"] = percentile(ms, 0.9);
    j["cpu_median_ms"] = percentile(cpuMs, 0.5);  // all threads: fair on a busy machine
    j["cpu_p90_ms"] = percentile(cpuMs, 0.9);
    fmt::print("{}\n", j.dump());
}

void setup(CLI::App& bench) {
    auto* cmd = bench.add_subcommand("frame", "Studio scene frame time with N points");
    auto o = std::make_shared<Options>();
    addInt(*cmd, "--points", o->points, 1, 50000000, "Points")->capture_default_str();
    addInt(*cmd, "--width", o->width, 16, 8192, "Frame width")->capture_default_str();
    addInt(*cmd, "--height", o->height, 16, 8192, "Frame height")->capture_default_str();
    addInt(*cmd, "--frames", o->frames, 1, 10000, "Frames timed")->capture_default_str();
    addChoice(*cmd, "--backend", o->backend, knownContextBackends(),
              "GL backend: osmesa, glfw, auto")
        ->capture_default_str();
    cmd->callback([o] { run(*o); });
}

}  // namespace
PROREFF_BENCH(frame, setup);
}  // namespace proreff::app
