// proreff info PATH [--json]: what a connectivity file, a folder of connectivity files, or a data
// folder holds: viewpoints, edges, components, floors, edge lengths and degrees per scan, plus a
// summary (medians, pooled means, floor-count histogram).
#include <fmt/core.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>

#include "app/commands.h"
#include "core/errors.h"
#include "core/matterport/house_file.h"
#include "core/matterport/images.h"  // houseFilePath
#include "core/world/connectivity.h"
#include "core/world/data_folder.h"
#include "core/world/floors.h"
#include "core/world/graph_stats.h"

namespace proreff::app {
namespace {

namespace fs = std::filesystem;

constexpr std::string_view kSuffix = "_connectivity.json";

struct ScanSource {
    std::string scan;
    fs::path connectivity;
    std::optional<fs::path> house;  ///< where the scan's .house file would be (data folders)
};

std::string scanNameOf(const fs::path& file) {
    const std::string name = file.filename().string();
    if (name.size() > kSuffix.size() && name.ends_with(kSuffix))
        return name.substr(0, name.size() - kSuffix.size());
    return file.stem().string();
}

std::vector<ScanSource> sourcesOf(const fs::path& path) {
    std::error_code ec;
    if (fs::is_regular_file(path, ec)) return {{scanNameOf(path), path, std::nullopt}};
    if (!fs::is_directory(path, ec)) throw DataError(path.string(), "no such file or folder");
    std::vector<ScanSource> sources;
    if (isDataFolder(path)) {
        const DataFolder folder = openDataFolder(path);
        for (const std::string& scan : folder.scans)
            sources.push_back({scan, connectivityPath(path, scan), houseFilePath(path, scan)});
        if (sources.empty()) throw DataError(scanListPath(path).string(), "lists no scans");
        return sources;
    }
    for (const fs::directory_entry& entry : fs::directory_iterator(path, ec)) {
        const std::string name = entry.path().filename().string();
        std::error_code fileEc;
        if (entry.is_regular_file(fileEc) && name.size() > kSuffix.size() &&
            name.ends_with(kSuffix))
            sources.push_back({scanNameOf(entry.path()), entry.path(), std::nullopt});
    }
    if (ec) throw DataError(path.string(), "cannot list folder: " + ec.message());
    if (sources.empty())
        throw DataError(path.string(),
                        "holds no *_connectivity.json files and is not a data folder "
                        "(scans.txt + connectivity/)");
    std::sort(sources.begin(), sources.end(),
              [](const ScanSource& a, const ScanSource& b) { return a.scan < b.scan; });
    return sources;
}

/// Floor per viewpoint and where it came from ("inferred" or "house").
std::pair<std::vector<int>, std::string> floorsOf(const std::vector<Viewpoint>& viewpoints,
                                                  const ScanSource& source) {
    if (source.house && fs::exists(*source.house))
        return {floorsFromHouse(viewpoints, readHouseFile(*source.house)), "house"};
    return {inferFloors(viewpoints), "inferred"};
}

nlohmann::ordered_json toJson(const GraphStats& s, const ScanSource& source,
                              const std::string& floorSource) {
    nlohmann::ordered_json j;
    j["scan"] = s.scan;
    j["file"] = source.connectivity.string();
    j["viewpoints"] = s.viewpoints;
    j["included"] = s.included;
    j["edges"] = s.edges;
    j["components"] = s.components;
    j["floors"] = s.floors;
    j["floor_source"] = floorSource;
    j["asymmetric_pairs"] = s.asymmetricPairs;
    j["mean_edge"] = s.meanEdge;
    j["median_edge"] = s.medianEdge;
    j["p90_edge"] = s.p90Edge;
    j["mean_degree"] = s.meanDegree;
    j["median_degree"] = s.medianDegree;
    j["mean_height"] = s.meanHeight;
    return j;
}

void printTable(const std::vector<GraphStats>& stats) {
    fmt::print("{:<14} {:>6} {:>6} {:>6} {:>5} {:>6} {:>8} {:>8} {:>8} {:>7} {:>7} {:>7}\n", "scan",
               "views", "incl", "edges", "comp", "floors", "edge_m", "edge_med", "edge_p90", "deg",
               "deg_med", "height");
    for (const GraphStats& s : stats)
        fmt::print(
            "{:<14} {:>6} {:>6} {:>6} {:>5} {:>6} {:>8.2f} {:>8.2f} {:>8.2f} {:>7.2f} {:>7.1f} "
            "{:>7.2f}\n",
            s.scan, s.viewpoints, s.included, s.edges, s.components, s.floors, s.meanEdge,
            s.medianEdge, s.p90Edge, s.meanDegree, s.medianDegree, s.meanHeight);
    if (stats.size() < 2) return;
    const GraphStatsSummary sum = summarizeGraphStats(stats);
    std::vector<double> views, edges, comps, floors;
    for (const GraphStats& s : stats) {
        views.push_back(s.viewpoints);
        edges.push_back(s.edges);
        comps.push_back(s.components);
        floors.push_back(s.floors);
    }
    fmt::print(
        "{:<14} {:>6} {:>6} {:>6} {:>5} {:>6} {:>8.2f} {:>8.2f} {:>8.2f} {:>7.2f} {:>7.1f} "
        "{:>7.2f}\n",
        "median/pooled", quantile(views, 0.5), sum.medianIncluded, quantile(edges, 0.5),
        quantile(comps, 0.5), quantile(floors, 0.5), sum.meanEdge, sum.medianEdge, sum.p90Edge,
        sum.meanDegree, sum.medianOfMedianDegree, sum.meanHeight);
    fmt::print("\n{} buildings; included viewpoints median {} (quartiles {} / {}; {} to {})\n",
               sum.buildings, sum.medianIncluded, sum.q1Included, sum.q3Included, sum.minIncluded,
               sum.maxIncluded);
    std::string histogram;
    for (const auto& [count, buildings] : sum.floorHistogram)
        histogram += fmt::format(" {}:{}", count, buildings);
    fmt::print("floors per building:{}\n", histogram);
    fmt::print("buildings with several components: {}\n", sum.multiComponentBuildings);
}

void setup(CLI::App& root) {
    auto* cmd = root.add_subcommand(
        "info",
        "What a connectivity file, a folder of them, or a data folder holds: viewpoints, "
        "edges, components, floors");
    static std::string path;
    static bool json = false;
    cmd->add_option("PATH", path,
                    "connectivity file, folder of *_connectivity.json, or data folder")
        ->required();
    cmd->add_flag("--json", json, "print a JSON list, one object per scan");
    cmd->callback([] {
        std::vector<GraphStats> stats;
        nlohmann::ordered_json list = nlohmann::ordered_json::array();
        for (const ScanSource& source : sourcesOf(path)) {
            const std::vector<Viewpoint> viewpoints = readConnectivity(source.connectivity);
            const auto [floors, floorSource] = floorsOf(viewpoints, source);
            stats.push_back(computeGraphStats(source.scan, viewpoints, floors));
            list.push_back(toJson(stats.back(), source, floorSource));
        }
        if (json)
            fmt::print("{}\n", list.dump(2));
        else
            printTable(stats);
    });
}

}  // namespace
PROREFF_VERB(info, setup);
}  // namespace proreff::app
