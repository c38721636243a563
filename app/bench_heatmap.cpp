// proreff bench heatmap: the studio's heatmap update for a text query on N points of E float16
// embeddings: text embedding (world encoder) -> cosine per point -> scalar buffer upload.
// Prints one JSON line: median and 90th percentile of the whole update and of its parts.
#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <nlohmann/json.hpp>
#include <random>

#include "app/bench.h"
#include "app/option_checks.h"
#include "core/features/similarity.h"
#include "core/io/float16.h"
#include "core/synthhouse/synth_encoders.h"
#include "renderer/gl_context.h"
#include "renderer/point_renderer.h"

namespace proreff::app {
namespace {

struct Options {
    int points = 1000000, updates = 10;
    std::string encoder = "synth-dino";
};

double percentile(std::vector<double> v, double q) {
    std::sort(v.begin(), v.end());
    return v[std::min(v.size() - 1, size_t(q * double(v.size() - 1) + 0.5))];
}

void run(const Options& o) {
    const auto encoder = createWorldEncoder(o.encoder);
    const size_t n = size_t(o.points), dim = size_t(encoder->dim());
    std::vector<uint16_t> embeddings(n * dim);
    {
        std::mt19937 rng(3);
        std::normal_distribution<float> g(0.f, 1.f / std::sqrt(float(dim)));
        std::vector<float> pool(dim * 64 + 1);
        for (auto& v : pool) v = g(rng);
        std::uniform_int_distribution<size_t> offset(0, dim * 63);
        for (size_t i = 0; i < n; ++i)
            floatsToHalves(pool.data() + offset(rng), embeddings.data() + i * dim, dim);
    }
    auto ctx = createContext("osmesa", 64, 64);
    std::vector<Eigen::Vector3f> positions(n, Eigen::Vector3f::Zero());
    PointRenderer points;
    points.setPositions(positions);
    const std::vector<std::string> queries = {"kettle", "bed", "towel", "remote", "cup", "sofa"};
    std::vector<double> total, cpu, text, cosine, upload;
    for (int u = 0; u <= o.updates; ++u) {
        const double c0 = cpuSeconds();
        const auto t0 = std::chrono::steady_clock::now();
        const Eigen::VectorXf q = encoder->encodeText(queries[size_t(u) % queries.size()]);
        const auto t1 = std::chrono::steady_clock::now();
        const std::vector<float> s = cosineToQueryHalf(embeddings.data(), n, q);
        const auto t2 = std::chrono::steady_clock::now();
        points.setScalars(s);
        ctx->swapBuffers();  // glFinish: the upload has landed
        const auto t3 = std::chrono::steady_clock::now();
        if (u == 0) continue;  // warm-up
        auto ms = [](auto a, auto b) {
            return std::chrono::duration<double, std::milli>(b - a).count();
        };
        total.push_back(ms(t0, t3));
        cpu.push_back((cpuSeconds() - c0) * 1e3);
        text.push_back(ms(t0, t1));
        cosine.push_back(ms(t1, t2));
        upload.push_back(ms(t2, t3));
    }
    nlohmann::json j;
    j["bench"] = "heatmap";
    j["encoder"] = o.encoder;
    j["points"] = o.points;
    j["dim"] = dim;
    j["updates"] = o.updates;
    j["median_ms"] = percentile(total, 0.5);
    j["p90_ms"] = percentile(total, 0.9);
    j["cpu_median_ms"] = percentile(cpu, 0.5);  // all threads
    j["cpu_p90_ms"] = percentile(cpu, 0.9);
    j["text_ms"] = percentile(text, 0.5);
    j["similarity_ms"] = percentile(cosine, 0.5);
    j["upload_ms"] = percentile(upload, 0.5);
    j["scalar_uploads"] = points.uploads().scalars;
    j["position_uploads"] = points.uploads().positions;
    fmt::print("{}\n", j.dump());
}

void setup(CLI::App& bench) {
    auto* cmd = bench.add_subcommand("heatmap", "Text-query heatmap update on N points");
    auto o = std::make_shared<Options>();
    addInt(*cmd, "--points", o->points, 1, 20000000, "Points")->capture_default_str();
    addInt(*cmd, "--updates", o->updates, 1, 1000, "Updates timed")->capture_default_str();
    addChoice(*cmd, "--encoder", o->encoder, {"synth-dino", "synth-clip"},
              "synth-dino (E=768) or synth-clip (E=512)")
        ->capture_default_str();
    cmd->callback([o] { run(*o); });
}

}  // namespace
PROREFF_BENCH(heatmap, setup);
}  // namespace proreff::app
