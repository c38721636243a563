#include "app/figures_sensitivity.h"

#include <fmt/format.h>

#include <map>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include "core/errors.h"
#include "core/io/file_bytes.h"
#include "core/viz/charts.h"
#include "core/viz/image_ops.h"

namespace proreff::app {

namespace fs = std::filesystem;

namespace {

nlohmann::json readJson(const fs::path& file) {
    if (!fs::exists(file)) throw DataError(file.string(), "missing (not a proreff search run?)");
    try {
        return nlohmann::json::parse(readFileBytes(file));
    } catch (const nlohmann::json::exception& e) {
        throw DataError(file.string(), std::string("not valid JSON: ") + e.what());
    }
}

struct Knob {
    const char* name;
    float SynthEncoderKnobs::*member;
};

constexpr Knob kKnobs[] = {{"encoder noise scale", &SynthEncoderKnobs::noiseScale},
                           {"language prior strength", &SynthEncoderKnobs::priorStrength},
                           {"distractor rate", &SynthEncoderKnobs::distractorRate}};

}  // namespace

SensitivityRun readSensitivityRun(const fs::path& folder) {
    SensitivityRun run;
    run.folder = folder;
    const fs::path runFile = folder / "run.json", tableFile = folder / "table.json";
    const nlohmann::json settings = readJson(runFile), table = readJson(tableFile);
    try {
        if (settings.contains("encoder_knobs")) {
            const auto& k = settings.at("encoder_knobs");
            run.knobs.noiseScale = k.at("noise_scale").get<float>();
            run.knobs.priorStrength = k.at("prior_strength").get<float>();
            run.knobs.distractorRate = k.at("distractor_rate").get<float>();
        }
    } catch (const nlohmann::json::exception& e) {
        throw DataError(runFile.string(), std::string("bad encoder_knobs: ") + e.what());
    }
    try {
        for (const auto& row : table.at("table1").at("rows"))
            if (!row.at("spl").is_null())
                run.spl.emplace_back(row.at("label").get<std::string>(),
                                     row.at("spl").get<double>());
    } catch (const nlohmann::json::exception& e) {
        throw DataError(tableFile.string(), std::string("bad Table I: ") + e.what());
    }
    return run;
}

cv::Mat sensitivityFigure(const std::vector<SensitivityRun>& runs) {
    const SynthEncoderKnobs defaults;
    std::vector<cv::Mat> panels;
    std::vector<ChartSeries> legend;
    for (const Knob& knob : kKnobs) {
        // Runs whose other knobs are at their defaults, by this knob's value.
        std::map<float, const SensitivityRun*> byValue;
        for (const SensitivityRun& r : runs) {
            bool othersDefault = true;
            for (const Knob& other : kKnobs)
                if (other.member != knob.member && r.knobs.*other.member != defaults.*other.member)
                    othersDefault = false;
            if (othersDefault) byValue[r.knobs.*knob.member] = &r;
        }
        if (byValue.size() < 2) continue;
        std::vector<std::string> agents;
        for (const auto& [value, run] : byValue)
            for (const auto& [agent, spl] : run->spl)
                if (std::find(agents.begin(), agents.end(), agent) == agents.end())
                    agents.push_back(agent);
        std::vector<ChartSeries> series;
        for (size_t a = 0; a < agents.size(); ++a) {
            ChartSeries s{agents[a], {}, {}, chartColor(a)};
            for (const auto& [value, run] : byValue)
                for (const auto& [agent, spl] : run->spl)
                    if (agent == agents[a]) s.x.push_back(value), s.y.push_back(100.0 * spl);
            series.push_back(std::move(s));
        }
        ChartAxes axes;
        axes.title =
            fmt::format("SPL against the {} (default {:g})", knob.name, defaults.*knob.member);
        axes.xLabel = knob.name;
        axes.yLabel = "SPL (%)";
        axes.xMin = byValue.begin()->first;
        axes.xMax = byValue.rbegin()->first;
        axes.yMin = 0;
        axes.yMax = 100;
        axes.legend = false;
        axes.markers = true;
        panels.push_back(linePlot(series, axes, 720, 520));
        if (series.size() > legend.size()) legend = series;
    }
    if (panels.empty())
        throw UsageError(
            "--sensitivity: no knob takes two values among runs whose other knobs "
            "are at their defaults");
    panels.push_back(chartLegend(legend, 300, 520));
    cv::Mat out;
    cv::hconcat(panels, out);
    return out;
}

fs::path writeSensitivityFigure(const std::vector<fs::path>& runs, const fs::path& outDir) {
    std::vector<SensitivityRun> read;
    for (const fs::path& r : runs) read.push_back(readSensitivityRun(r));
    fs::create_directories(outDir);
    const fs::path out = outDir / "sensitivity.png";
    writePng(out.string(), sensitivityFigure(read));
    return out;
}

}  // namespace proreff::app
