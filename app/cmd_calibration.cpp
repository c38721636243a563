// proreff calibration: the stand-in encoders' similarity table (SYNTHHOUSE.md, "The stand-in
// encoders") measured on a data folder, pooled over the target categories present.
#include <fmt/core.h>
#include <fmt/ranges.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "app/commands.h"
#include "core/features/calibration_run.h"
#include "core/io/file_bytes.h"
#include "core/synthhouse/catalogue.h"
#include "core/synthhouse/synth_encoders.h"
#include "core/util/progress.h"

namespace proreff::app {
namespace {

namespace fs = std::filesystem;

struct CalibrationVerbOptions {
    fs::path data;
    std::string encoder = "synth-dino";
    int grid = 0;
    std::vector<std::string> scans;
    size_t targets = 0;
    size_t maxImages = 0;
    int threads = 0;
    std::string rooms = "data";
    fs::path json, markdown;
};

constexpr const char* kRowKeys[kCalibrationRows] = {
    "target_filling",    "target_partly", "target_trace", "look_alike_filling",
    "look_alike_partly", "same_room",     "elsewhere"};

nlohmann::ordered_json bandJson(bool hasBand, float low, float high) {
    if (!hasBand) return nullptr;
    return {low, high};
}

nlohmann::ordered_json pooledJson(const PooledCalibrationBucket& b) {
    return {{"row", kRowKeys[int(b.row)]},
            {"label", b.label},
            {"band", bandJson(b.hasBand, b.bandLow, b.bandHigh)},
            {"count", b.count},
            {"targets", b.targets},
            {"mean", b.mean},
            {"p5", b.p5},
            {"median", b.median},
            {"p95", b.p95},
            {"mean_min", b.meanMin},
            {"mean_max", b.meanMax},
            {"in_band", b.hasBand ? nlohmann::ordered_json(b.meanInBand()) : nullptr}};
}

nlohmann::ordered_json reportJson(const CalibrationReport& r) {
    nlohmann::ordered_json rows = nlohmann::ordered_json::array();
    for (const CalibrationBucket& b : r.buckets)
        rows.push_back({{"row", kRowKeys[int(b.row)]},
                        {"count", b.count},
                        {"mean", b.mean},
                        {"p5", b.p5},
                        {"median", b.median},
                        {"p95", b.p95},
                        {"in_band", b.hasBand ? nlohmann::ordered_json(b.meanInBand()) : nullptr}});
    return {{"target", r.target}, {"target_rooms", r.targetRooms}, {"rows", rows}};
}

/// One line per target: the mean of each banded row.
std::string perTargetMarkdown(const CalibrationRun& run) {
    std::string out =
        "| target | target rooms | filling | partly | look-alike | same room "
        "| elsewhere |\n|---|---|---:|---:|---:|---:|---:|\n";
    const auto cell = [](const CalibrationBucket& b) {
        return b.count == 0 ? std::string("-") : fmt::format("{:.3f}", b.mean);
    };
    using R = CalibrationRow;
    for (const CalibrationReport& r : run.perTarget) {
        std::string rooms;
        for (const std::string& room : r.targetRooms) rooms += (rooms.empty() ? "" : " ") + room;
        out += fmt::format("| {} | {} | {} | {} | {} | {} | {} |\n", r.target,
                           rooms.empty() ? "-" : rooms, cell(r.bucket(R::TargetFilling)),
                           cell(r.bucket(R::TargetPartly)), cell(r.bucket(R::LookAlikeFilling)),
                           cell(r.bucket(R::SameRoom)), cell(r.bucket(R::Elsewhere)));
    }
    return out;
}

/// Target -> the rooms of the catalogue's room prior ("*", any room, is left out).
std::map<std::string, std::vector<std::string>> priorRooms() {
    std::map<std::string, std::vector<std::string>> out;
    for (const auto& [category, rooms] : synthCatalogue().categoryRoomPrior())
        for (const auto& [room, weight] : rooms)
            if (weight > 0 && room != "*") out[category].push_back(room);
    return out;
}

void run(const CalibrationVerbOptions& o) {
    const auto encoder = createWorldEncoder(o.encoder, o.grid);
    CalibrationRunOptions options;
    options.scans = o.scans;
    options.targetCategories = synthCatalogue().targetCategories();
    options.maxTargets = o.targets;
    options.maxImages = o.maxImages;
    options.threads = o.threads;
    if (o.rooms == "prior") options.targetRooms = priorRooms();
    std::unique_ptr<ProgressBar> bar;
    options.onImage = [&](size_t total) {
        if (!bar)
            bar =
                std::make_unique<ProgressBar>(fmt::format("calibrate {} {}x{}", encoder->name(),
                                                          encoder->gridRows(), encoder->gridCols()),
                                              total, "images");
        bar->advance();
    };
    const CalibrationRun result = calibrateOnData(o.data, *encoder, options);
    if (bar) bar->finish();

    const std::string header = fmt::format(
        "{} scans ({}), {} rig images, {} show a target, {} encoded; grid {}x{}; target rooms "
        "from {}\n\n",
        result.scans.size(), fmt::format("{}", fmt::join(result.scans, ", ")), result.imagesRead,
        result.imagesWithTarget, result.imagesEncoded, encoder->gridRows(), encoder->gridCols(),
        o.rooms);
    const std::string markdown = header + result.pooled.toMarkdown() +
                                 "\nPer target (row means):\n\n" + perTargetMarkdown(result);
    fmt::print("{}", markdown);
    for (const PooledCalibrationBucket& b : result.pooled.buckets) {
        if (!b.hasBand || b.meanInBand()) continue;
        if (b.count == 0)
            fmt::print("warning: row '{}' has no patches\n", b.label);
        else
            fmt::print("warning: row '{}' mean {:.3f} is outside its band {:.2f} - {:.2f}\n",
                       b.label, b.mean, b.bandLow, b.bandHigh);
    }
    if (!o.markdown.empty()) writeFileAtomic(o.markdown, markdown);
    if (!o.json.empty()) {
        nlohmann::ordered_json rows = nlohmann::ordered_json::array();
        for (const PooledCalibrationBucket& b : result.pooled.buckets)
            rows.push_back(pooledJson(b));
        nlohmann::ordered_json perTarget = nlohmann::ordered_json::array();
        for (const CalibrationReport& r : result.perTarget) perTarget.push_back(reportJson(r));
        const nlohmann::ordered_json j{{"encoder", encoder->name()},
                                       {"grid", {encoder->gridRows(), encoder->gridCols()}},
                                       {"scans", result.scans},
                                       {"rooms", o.rooms},
                                       {"targets", result.targets},
                                       {"images_read", result.imagesRead},
                                       {"images_with_target", result.imagesWithTarget},
                                       {"images_encoded", result.imagesEncoded},
                                       {"rows", rows},
                                       {"per_target", perTarget}};
        writeFileAtomic(o.json, j.dump(1) + "\n");
    }
}

void setup(CLI::App& root) {
    auto o = std::make_shared<CalibrationVerbOptions>();
    auto* cmd = root.add_subcommand(
        "calibration", "Measure the encoder's similarity table (SYNTHHOUSE.md) on a data folder");
    cmd->add_option("--data", o->data, "Data folder with instance images (proreff generate)")
        ->required();
    cmd->add_option("--encoder", o->encoder, "synth-dino | synth-clip | torchscript:PATH")
        ->capture_default_str();
    cmd->add_option("--grid", o->grid, "Patch grid side (0 = the encoder's default)");
    cmd->add_option("--scans", o->scans, "Only these scans (default: all)")->delimiter(',');
    cmd->add_option("--targets", o->targets, "At most N target categories (0 = all present)");
    cmd->add_option("--max-images", o->maxImages,
                    "Encode at most N of the images showing a target, evenly spaced (0 = all)");
    cmd->add_option("--rooms", o->rooms,
                    "Rooms of the 'same room type' row: data (where the target's instances stand, "
                    "unusual placements included) | prior (the catalogue's room prior)")
        ->check(CLI::IsMember({"data", "prior"}))
        ->capture_default_str();
    cmd->add_option("--threads", o->threads, "Worker threads (0 = all cores)");
    cmd->add_option("--json", o->json, "Write the tables as JSON");
    cmd->add_option("--markdown", o->markdown, "Write the printed tables as Markdown");
    cmd->callback([o] { run(*o); });
}

}  // namespace
PROREFF_VERB(calibration, setup);
}  // namespace proreff::app
