// proreff calibration: the stand-in encoders' similarity table (README, "Calibration, measured")
// measured on a data folder, pooled over the target categories present; the language prior's
// agreement with the generator; the confusion table over whole spins.
#include <fmt/core.h>
#include <fmt/ranges.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "app/commands.h"
#include "app/option_checks.h"
#include "core/data/data_profile.h"
#include "core/errors.h"
#include "core/features/calibration_run.h"
#include "core/features/encoder_factory.h"
#include "core/features/language_prior.h"
#include "core/io/file_bytes.h"
#include "core/io/output_policy.h"
#include "core/synthhouse/catalogue.h"
#include "core/synthhouse/prior_agreement.h"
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
    long spins = 0;
    float tau = 0.3f, tauStop = 0.55f;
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

/// Target -> the rooms of the text encoders' language prior.
std::map<std::string, std::vector<std::string>> priorRooms() {
    std::map<std::string, std::vector<std::string>> out;
    for (const auto& [category, rooms] : languagePrior())
        for (const auto& [room, weight] : rooms)
            if (weight > 0 && room != "*") out[category].push_back(room);
    return out;
}

std::string percent(double share) {
    return fmt::format("{:.1f}%", 100.0 * share);
}

std::string confusionMarkdown(const CalibrationRun& run, const ConfusionOptions& c) {
    std::string out = fmt::format(
        "| target | spins | points > {0} | not target | of them look-alike | points > {1} | "
        "not target | stop passes | false stop |\n|---|---:|---:|---:|---:|---:|---:|---:|---:|\n",
        c.tau, c.tauStop);
    TargetConfusion all{"all targets"};
    for (const TargetConfusion& t : run.confusion) {
        out += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", t.target,
                           t.viewpoints, t.aboveTau, percent(t.offShareTau()),
                           percent(t.aboveTauOff ? double(t.aboveTauLookAlike) / t.aboveTauOff : 0),
                           t.aboveStop, percent(t.offShareStop()), percent(t.stopShare()),
                           percent(t.falseStopShare()));
        all += t;
    }
    out +=
        fmt::format("| **all targets** | {} | {} | {} | {} | {} | {} | {} | {} |\n", all.viewpoints,
                    all.aboveTau, percent(all.offShareTau()),
                    percent(all.aboveTauOff ? double(all.aboveTauLookAlike) / all.aboveTauOff : 0),
                    all.aboveStop, percent(all.offShareStop()), percent(all.stopShare()),
                    percent(all.falseStopShare()));
    return out;
}

std::string agreementMarkdown(const PriorAgreement& a) {
    return fmt::format(
        "Language prior vs the generator's placement rules ({} target categories x {} room "
        "types): correlation {:.3f}, mean row cosine {:.3f}; the generator uses {} (category, "
        "room) pairs, the prior {}; {} shared, {} unknown to the prior, {} the generator never "
        "uses.\n",
        a.categories.size(), a.rooms.size(), a.correlation, a.meanRowCosine, a.placed, a.written,
        a.shared, a.missing, a.spurious);
}

nlohmann::ordered_json priorJson(const PriorAgreement& a) {
    return {{"categories", a.categories.size()},
            {"rooms", a.rooms.size()},
            {"correlation", a.correlation},
            {"mean_row_cosine", a.meanRowCosine},
            {"placed", a.placed},
            {"written", a.written},
            {"shared", a.shared},
            {"missing", a.missing},
            {"spurious", a.spurious}};
}

nlohmann::ordered_json confusionJson(const TargetConfusion& t) {
    return {{"target", t.target},
            {"spins", t.viewpoints},
            {"patches", t.patches},
            {"above_tau", t.aboveTau},
            {"above_tau_not_target", t.aboveTauOff},
            {"above_tau_look_alike", t.aboveTauLookAlike},
            {"above_tau_stop", t.aboveStop},
            {"above_tau_stop_not_target", t.aboveStopOff},
            {"stop_spins", t.stopViewpoints},
            {"false_stop_spins", t.falseStopViewpoints},
            {"not_target_share_tau", t.offShareTau()},
            {"not_target_share_tau_stop", t.offShareStop()},
            {"stop_share", t.stopShare()},
            {"false_stop_share", t.falseStopShare()}};
}

void run(const CalibrationVerbOptions& o) {
    declareInputTree(o.data, "the data folder");
    claimOutput(o.json, "--json");
    claimOutput(o.markdown, "--markdown");
    if (!(o.tau > 0 && o.tau < 1) || !(o.tauStop > 0 && o.tauStop < 1))
        throw UsageError("--tau and --tau-stop must lie in (0, 1)");
    if (o.spins < -1) throw UsageError("--spins must be -1 (no table), 0 (all) or a count");
    const auto encoder = DataProfile(o.data).encoder(o.encoder, o.grid);
    CalibrationRunOptions options;
    options.scans = o.scans;
    options.targetCategories = synthCatalogue().targetCategories();
    options.maxTargets = o.targets;
    options.maxImages = o.maxImages;
    options.threads = o.threads;
    options.maxSpins = o.spins;
    options.confusion = {o.tau, o.tauStop};
    if (o.rooms == "prior") options.targetRooms = priorRooms();
    std::unique_ptr<ProgressBar> bar;
    size_t barTotal = 0;
    options.onImage = [&](size_t total) {
        if (!bar || total != barTotal) {  // the confusion pass starts a second bar
            if (bar) bar->finish();
            bar = std::make_unique<ProgressBar>(
                fmt::format("{} {} {}x{}", bar ? "spins" : "calibrate", encoder->name(),
                            encoder->gridRows(), encoder->gridCols()),
                total, "images");
            barTotal = total;
        }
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
    const PriorAgreement agreement = measurePriorAgreement();
    std::string markdown = header + result.pooled.toMarkdown() + "\nPer target (row means):\n\n" +
                           perTargetMarkdown(result) + "\n" + agreementMarkdown(agreement);
    if (!result.confusion.empty())
        markdown +=
            fmt::format(
                "\nConfusion over {} whole spins (the points of a viewpoint's 18 images; a target "
                "counts in the scans where it has an instance): the share of points above tau and "
                "tau_stop that show no pixel of the target, and the share of spins that pass the "
                "stop test (false: only through such points).\n\n",
                result.spinsEncoded) +
            confusionMarkdown(result, options.confusion);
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
        nlohmann::ordered_json confusion = nlohmann::ordered_json::array();
        for (const TargetConfusion& t : result.confusion) confusion.push_back(confusionJson(t));
        const nlohmann::ordered_json j{{"encoder", encoder->name()},
                                       {"grid", {encoder->gridRows(), encoder->gridCols()}},
                                       {"scans", result.scans},
                                       {"rooms", o.rooms},
                                       {"targets", result.targets},
                                       {"images_read", result.imagesRead},
                                       {"images_with_target", result.imagesWithTarget},
                                       {"images_encoded", result.imagesEncoded},
                                       {"rows", rows},
                                       {"per_target", perTarget},
                                       {"prior_agreement", priorJson(agreement)},
                                       {"tau", o.tau},
                                       {"tau_stop", o.tauStop},
                                       {"spins", result.spinsEncoded},
                                       {"confusion", confusion}};
        writeFileAtomic(o.json, j.dump(1) + "\n");
    }
}

void setup(CLI::App& root) {
    auto o = std::make_shared<CalibrationVerbOptions>();
    auto* cmd = root.add_subcommand(
        "calibration",
        "Measure the encoder's similarity table, its confusion (false positives, stop-test "
        "share) and the language prior's agreement with the generator on a data folder");
    cmd->add_option("--data", o->data, "Data folder with instance images (proreff generate)")
        ->required();
    addChoice(*cmd, "--encoder", o->encoder, knownEncoderSpecs(),
              "synth-dino | synth-clip | torchscript:PATH")
        ->capture_default_str();
    addInt(*cmd, "--grid", o->grid, 0, 1024, "Patch grid side (0 = the encoder's default)");
    cmd->add_option("--scans", o->scans, "Only these scans (default: all)")->delimiter(',');
    addInt(*cmd, "--targets", o->targets, 0, kMaxCount,
           "At most N target categories (0 = all present)");
    addInt(*cmd, "--max-images", o->maxImages, 0, kMaxCount,
           "Encode at most N of the images showing a target, evenly spaced (0 = all)");
    addChoice(*cmd, "--rooms", o->rooms, {"data", "prior"},
              "Rooms of the 'same room type' row: data (where the target's instances stand, "
              "unusual placements included) | prior (the catalogue's room prior)")
        ->capture_default_str();
    addInt(*cmd, "--spins", o->spins, -1, kMaxCount,
           "Viewpoints (whole 18-image spins) for the confusion table, evenly spaced "
           "(0 = all, -1 = no table)")
        ->capture_default_str();
    addReal(*cmd, "--tau", o->tau, 0, 1, true, true, "Exploit threshold of the confusion table")
        ->capture_default_str();
    addReal(*cmd, "--tau-stop", o->tauStop, 0, 1, true, true,
            "Stop threshold of the confusion table")
        ->capture_default_str();
    addInt(*cmd, "--threads", o->threads, 0, kMaxThreads, "Worker threads (0 = all cores)");
    cmd->add_option("--json", o->json, "Write the tables as JSON");
    cmd->add_option("--markdown", o->markdown, "Write the printed tables as Markdown");
    cmd->callback([o] { run(*o); });
}

}  // namespace
PROREFF_VERB(calibration, setup);
}  // namespace proreff::app
