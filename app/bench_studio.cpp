// proreff bench studio: how long the studio's UI thread is held by the actions a user takes on a
// real building (a text query, a pick, switching the colouring), headless at WIDTHxHEIGHT. For
// each action: ui_ms, the action's call plus the next frame (what the window waits for), and
// done_ms, until its background work is in and shown (settle). Prints one JSON line.
#include <fmt/core.h>

#include <chrono>
#include <nlohmann/json.hpp>

#include "app/bench.h"
#include "app/option_checks.h"
#include "app/studio/studio.h"
#include "app/studio/studio_script.h"

namespace proreff::app {
namespace {

struct Options {
    std::string data, scan, model, query = "bed";
    int width = 1280, height = 720;
};

void run(const Options& o) {
    StudioOptions so;
    so.data = o.data;
    so.scan = o.scan;
    so.model = o.model;
    so.width = o.width;
    so.height = o.height;
    so.noticesOnStderr = true;  // stdout holds the one JSON line
    const auto t0 = std::chrono::steady_clock::now();
    Studio studio(so, /*headless=*/true);
    studio.settle();
    const double openS = secondsSince(t0);
    studio.frame();
    const size_t n = studio.data().positions.size();
    std::vector<std::string> actions = {"query " + o.query, fmt::format("pick-point {}", n / 2),
                                        "color height",     "color pca",
                                        "color similarity", "query " + o.query};
    if (!o.model.empty()) actions.insert(actions.end(), {"color cells", "color prediction"});
    nlohmann::json j;
    j["bench"] = "studio";
    j["scan"] = studio.data().scan;
    j["points"] = n;
    j["open_s"] = openS;
    nlohmann::json rows = nlohmann::json::array();
    for (const std::string& text : actions) {
        const ScriptLine line = scriptLineOf(text);
        const auto a0 = std::chrono::steady_clock::now();
        studioActions().run(studio, "<bench>", line);
        studio.frame();
        const double ui = secondsSince(a0) * 1e3;
        studio.settle();
        studio.frame();
        rows.push_back({{"action", text}, {"ui_ms", ui}, {"done_ms", secondsSince(a0) * 1e3}});
        fmt::print(stderr, "{}: ui {:.0f} ms, done {:.0f} ms\n", text, ui,
                   rows.back()["done_ms"].get<double>());
    }
    j["actions"] = rows;
    double worst = 0;
    for (const auto& r : rows) worst = std::max(worst, r["ui_ms"].get<double>());
    j["worst_ui_ms"] = worst;
    fmt::print("{}\n", j.dump());
}

void setup(CLI::App& bench) {
    auto* cmd =
        bench.add_subcommand("studio", "UI-thread time of the studio's query, pick and colouring");
    auto o = std::make_shared<Options>();
    cmd->add_option("--data", o->data, "Data folder")->required();
    cmd->add_option("--scan", o->scan, "Scan (default: the folder's first)");
    cmd->add_option("--model", o->model, "Trained field (adds the cells and prediction)");
    cmd->add_option("--query", o->query, "Object name of the text query")->capture_default_str();
    addInt(*cmd, "--width", o->width, 16, 8192, "Window width")->capture_default_str();
    addInt(*cmd, "--height", o->height, 16, 8192, "Window height")->capture_default_str();
    cmd->callback([o] { run(*o); });
}

}  // namespace
PROREFF_BENCH(studio, setup);
}  // namespace proreff::app
