#include "app/figures_training.h"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>

#include "core/errors.h"
#include "core/io/atomic_file.h"
#include "core/viz/charts.h"
#include "core/viz/image_ops.h"

namespace proreff::app {

namespace fs = std::filesystem;

namespace {

/// "lr1e-4.log.jsonl" -> "lr1e-4".
std::string logName(const fs::path& log) {
    std::string name = log.filename().string();
    for (const char* suffix : {".jsonl", ".log"})
        if (name.size() > std::string(suffix).size() && name.ends_with(suffix))
            name.resize(name.size() - std::string(suffix).size());
    return name;
}

}  // namespace

cv::Mat lossCurveFigure(const std::vector<NamedTrainingLog>& logs) {
    std::vector<ChartSeries> train, val;
    double xMax = 0, yMin = 1e300, yMax = -1e300;
    for (size_t i = 0; i < logs.size(); ++i) {
        ChartSeries t{logs[i].name, {}, {}, chartColor(i)}, v{logs[i].name, {}, {}, chartColor(i)};
        for (const TrainingLogRecord& r : logs[i].records) {
            const double x = r.triplets / 1e6;
            if (r.kind == "train" && r.trainLoss) t.x.push_back(x), t.y.push_back(*r.trainLoss);
            if ((r.kind == "val" || r.kind == "epoch") && r.valLoss)
                v.x.push_back(x), v.y.push_back(*r.valLoss);
        }
        for (const ChartSeries* s : {&t, &v})
            for (size_t k = 0; k < s->x.size(); ++k) {
                xMax = std::max(xMax, s->x[k]);
                yMin = std::min(yMin, s->y[k]);
                yMax = std::max(yMax, s->y[k]);
            }
        train.push_back(std::move(t));
        val.push_back(std::move(v));
    }
    if (std::all_of(train.begin(), train.end(), [](const ChartSeries& s) { return s.x.empty(); }))
        throw UsageError("--loss: no log holds a train-loss record");
    const double pad = 0.05 * std::max(1e-6, yMax - yMin);
    ChartAxes axes;
    axes.xLabel = "triplets seen (millions)";
    axes.yLabel = "cosine NLL";
    axes.xMin = 0;
    axes.xMax = std::max(xMax, 1e-6);
    axes.yMin = yMin - pad;
    axes.yMax = yMax + pad;
    axes.legend = false;
    axes.title = "train loss (mean of each log-every window)";
    cv::Mat left = linePlot(train, axes, 720, 520);
    axes.title = "validation loss (val viewpoints, with g as trained)";
    axes.markers = true;
    cv::Mat right = linePlot(val, axes, 720, 520);
    cv::Mat out;
    cv::hconcat(std::vector<cv::Mat>{left, right, chartLegend(train, 300, 520)}, out);
    return out;
}

std::string lossTable(const std::vector<NamedTrainingLog>& logs) {
    double most = 0;
    for (const NamedTrainingLog& l : logs)
        for (const TrainingLogRecord& r : l.records) most = std::max(most, r.triplets);
    const double bucket = niceTickStep(most, 5);   // columns at multiples of a round step
    std::map<long, std::map<size_t, double>> val;  // bucket -> log -> loss
    std::vector<std::optional<double>> lastTrain(logs.size()), lastGain(logs.size());
    for (size_t i = 0; i < logs.size(); ++i)
        for (const TrainingLogRecord& r : logs[i].records) {
            if ((r.kind == "val" || r.kind == "epoch") && r.valLoss)
                val[std::lround(r.triplets / bucket)][i] = *r.valLoss;
            if (r.kind == "train" && r.trainLoss) lastTrain[i] = r.trainLoss;
            if (r.valLoss && r.valLossShuffled) lastGain[i] = *r.valLossShuffled - *r.valLoss;
        }
    std::string md = "| run |";
    std::string rule = "|---|";
    for (const auto& [b, _] : val) {
        md += fmt::format(" val loss at {:g} M |", double(b) * bucket / 1e6);
        rule += "---:|";
    }
    md += " last train loss | query gain |\n" + rule + "---:|---:|\n";
    for (size_t i = 0; i < logs.size(); ++i) {
        md += "| " + logs[i].name + " |";
        for (const auto& [b, byLog] : val) {
            const auto it = byLog.find(i);
            md += it == byLog.end() ? " |" : fmt::format(" {:.3f} |", it->second);
        }
        md += lastTrain[i] ? fmt::format(" {:.3f} |", *lastTrain[i]) : std::string(" |");
        md += lastGain[i] ? fmt::format(" {:+.3f} |\n", *lastGain[i]) : std::string(" |\n");
    }
    return md;
}

fs::path writeLossCurveFigure(const std::vector<fs::path>& logs, const fs::path& outDir) {
    std::vector<NamedTrainingLog> read;
    for (const fs::path& log : logs) {
        bool cut = false;
        read.push_back({logName(log), readTrainingLog(log, &cut)});
        if (cut) fmt::print(stderr, "warning: {}: the last line is cut; skipped\n", log.string());
    }
    fs::create_directories(outDir);
    const fs::path out = outDir / "loss_curves.png";
    writePng(out.string(), lossCurveFigure(read));
    const std::string table = lossTable(read);
    AtomicFileWriter w(outDir / "loss_curves.md", false);
    w.write(table.data(), table.size());
    w.commit();
    fmt::print("{}", table);
    return out;
}

}  // namespace proreff::app
