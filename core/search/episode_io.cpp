#include "core/search/episode_io.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <limits>
#include <nlohmann/json.hpp>

#include "core/errors.h"
#include "core/io/file_bytes.h"

namespace proreff {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

json number(double v) {
    return std::isfinite(v) ? json(v) : json(nullptr);
}

json vector3(const Eigen::Vector3f& v) {
    if (!v.allFinite()) return nullptr;
    return json::array({v.x(), v.y(), v.z()});
}

json doubles(const std::vector<double>& values) {
    json out = json::array();
    for (double v : values) out.push_back(number(v));
    return out;
}

double real(const json& v, const char* key, double ifNull = kNaN) {
    if (v.is_null()) return ifNull;
    if (!v.is_number()) throw std::invalid_argument(std::string("\"") + key + "\" is not a number");
    return v.get<double>();
}

std::vector<std::string> ids(const json& j, const char* key) {
    const json& v = jsonField(j, key);
    if (!v.is_array()) throw std::invalid_argument(std::string("\"") + key + "\" is not an array");
    std::vector<std::string> out;
    for (const json& x : v) {
        if (!x.is_string())
            throw std::invalid_argument(std::string("\"") + key + "\" holds a non-string");
        out.push_back(x.get<std::string>());
    }
    return out;
}

std::vector<double> reals(const json& j, const char* key) {
    std::vector<double> out;
    const auto it = j.find(key);
    if (it == j.end() || it->is_null()) return out;
    if (!it->is_array())
        throw std::invalid_argument(std::string("\"") + key + "\" is not an array");
    for (const json& x : *it) out.push_back(real(x, key));
    return out;
}

Eigen::Vector3f point(const json& j, const char* key) {
    const auto it = j.find(key);
    if (it == j.end() || it->is_null()) return Eigen::Vector3f::Constant(NAN);
    if (!it->is_array() || it->size() != 3)
        throw std::invalid_argument(std::string("\"") + key + "\" is not 3 numbers");
    return {float(real((*it)[0], key)), float(real((*it)[1], key)), float(real((*it)[2], key))};
}

bool boolean(const json& j, const char* key) {
    const json& v = jsonField(j, key);
    if (!v.is_boolean()) throw std::invalid_argument(std::string("\"") + key + "\" is not a bool");
    return v.get<bool>();
}

int integer(const json& j, const char* key, int otherwise) {
    const auto it = j.find(key);
    if (it == j.end() || it->is_null()) return otherwise;
    if (!it->is_number_integer())
        throw std::invalid_argument(std::string("\"") + key + "\" is not an integer");
    return it->get<int>();
}

StepRecord parseStep(const json& j) {
    if (!j.is_object()) throw std::invalid_argument("a decision is not an object");
    StepRecord s;
    s.step = integer(j, "step", 0);
    s.at = jsonText(j, "at");
    s.to = j.contains("to") ? jsonText(j, "to") : "";
    s.passed = j.contains("passed") ? ids(j, "passed") : std::vector<std::string>{};
    DecisionInfo& i = s.info;
    i.mode = j.contains("mode") ? jsonText(j, "mode") : "";
    i.bestSimilarity =
        j.contains("best_similarity") ? real(j["best_similarity"], "best_similarity") : 0.0;
    i.level = integer(j, "level", -1);
    i.levelCosts = reals(j, "level_costs");
    i.runningBest = reals(j, "running_best");
    i.chosenCell = integer(j, "chosen_cell", -1);
    i.goalPoint = point(j, "goal_point");
    i.milliseconds = j.contains("ms") ? real(j["ms"], "ms") : 0.0;  // files before "timing"
    if (j.contains("cells")) {
        const json& cells = j["cells"];
        if (!cells.is_array()) throw std::invalid_argument("\"cells\" is not an array");
        for (const json& c : cells) {
            if (!c.is_object()) throw std::invalid_argument("a cell is not an object");
            CellScore cell;
            cell.center = point(c, "center");
            cell.points = integer(c, "points", 0);
            cell.visited = c.contains("visited") && boolean(c, "visited");
            cell.score = reals(c, "score");
            i.cells.push_back(std::move(cell));
        }
    }
    return s;
}

json humanJson(const HumanRecord& h) {
    json actions = json::array();
    for (const HumanStep& a : h.actions) {
        json step = {{"type", a.type}, {"s", number(a.seconds)}};
        if (a.type == "move") step["to"] = a.to;
        if (a.type == "look" || a.type == "found") {
            step["yaw"] = number(a.yaw);
            step["pitch"] = number(a.pitch);
        }
        actions.push_back(std::move(step));
    }
    return {{"participant", h.participant}, {"declared", h.declared}, {"declared_at", h.declaredAt},
            {"seconds", number(h.seconds)}, {"moves", h.moves},       {"actions", actions}};
}

HumanRecord parseHuman(const json& j) {
    if (!j.is_object()) throw std::invalid_argument("\"human\" is not an object");
    HumanRecord h;
    h.participant = jsonText(j, "participant");
    h.declared = jsonText(j, "declared");
    h.declaredAt = jsonText(j, "declared_at");
    h.seconds = real(jsonField(j, "seconds"), "seconds");
    h.moves = integer(j, "moves", 0);
    const json& actions = jsonField(j, "actions");
    if (!actions.is_array()) throw std::invalid_argument("\"human\".\"actions\" is not an array");
    for (const json& a : actions) {
        if (!a.is_object()) throw std::invalid_argument("a human action is not an object");
        HumanStep step;
        step.type = jsonText(a, "type");
        step.seconds = real(jsonField(a, "s"), "s");
        if (a.contains("to")) step.to = jsonText(a, "to");
        if (a.contains("yaw")) step.yaw = real(a["yaw"], "yaw");
        if (a.contains("pitch")) step.pitch = real(a["pitch"], "pitch");
        h.actions.push_back(std::move(step));
    }
    return h;
}

}  // namespace

std::string formatEpisode(const Episode& e) {
    json decisions = json::array();
    for (const StepRecord& s : e.decisions) {
        json cells = json::array();
        for (const CellScore& c : s.info.cells)
            cells.push_back({{"center", vector3(c.center)},
                             {"points", c.points},
                             {"visited", c.visited},
                             {"score", doubles(c.score)}});
        decisions.push_back({{"step", s.step},
                             {"at", s.at},
                             {"to", s.to},
                             {"passed", s.passed},
                             {"mode", s.info.mode},
                             {"best_similarity", number(s.info.bestSimilarity)},
                             {"level", s.info.level},
                             {"level_costs", doubles(s.info.levelCosts)},
                             {"running_best", doubles(s.info.runningBest)},
                             {"chosen_cell", s.info.chosenCell},
                             {"goal_point", vector3(s.info.goalPoint)},
                             {"cells", cells}});
    }
    // Every wall-clock figure under one key: same-seed runs differ only there.
    json decisionMs = json::array();
    for (const StepRecord& s : e.decisions) decisionMs.push_back(number(s.info.milliseconds));
    json j = {{"agent", e.agent},
              {"challenge", e.challenge},
              {"scan", e.scan},
              {"start", e.start},
              {"target", e.target},
              {"goals", e.goals},
              {"path", e.path},
              {"path_length", number(e.pathLength)},
              {"shortest", number(e.shortest)},
              {"steps", e.steps},
              {"success", e.success},
              {"stop_reason", e.stopReason},
              {"spl", number(e.spl)},
              {"shortest_region", number(e.shortestRegion)},
              {"spl_region", number(e.splRegion)},
              {"multi_floor", e.multiFloor},
              {"seed", e.seed},
              {"run_seed", e.runSeed ? json(*e.runSeed) : json(nullptr)},
              {"tau", number(e.tau)},
              {"decisions", decisions},
              {"timing", {{"decision_ms", decisionMs}}}};
    if (e.human) j["human"] = humanJson(*e.human);
    return j.dump();
}

Episode parseEpisode(std::string_view line) {
    json j;
    try {
        j = json::parse(line);
    } catch (const json::exception& e) {
        throw std::invalid_argument(std::string("not valid JSON (") + e.what() + ")");
    }
    if (!j.is_object()) throw std::invalid_argument("not a JSON object");
    Episode e;
    e.agent = jsonText(j, "agent");
    e.scan = jsonText(j, "scan");
    e.start = jsonText(j, "start");
    e.target = jsonText(j, "target");
    e.challenge = j.contains("challenge") ? jsonText(j, "challenge")
                                          : e.scan + "/" + e.start + "/" + e.target;
    if (e.agent.empty() || e.scan.empty() || e.start.empty())
        throw std::invalid_argument("empty agent, scan or start");
    e.goals = ids(j, "goals");
    e.path = ids(j, "path");
    e.pathLength = real(jsonField(j, "path_length"), "path_length");
    e.shortest = j.contains("shortest")
                     ? real(j["shortest"], "shortest", std::numeric_limits<double>::infinity())
                     : kNaN;
    const json& steps = jsonField(j, "steps");
    if (!steps.is_number_integer() || steps.get<int64_t>() < 0)
        throw std::invalid_argument("\"steps\" is not a count");
    e.steps = steps.get<int>();
    e.success = boolean(j, "success");
    e.stopReason = j.contains("stop_reason") ? jsonText(j, "stop_reason") : "";
    e.spl = real(jsonField(j, "spl"), "spl");
    e.shortestRegion = j.contains("shortest_region") ? real(j["shortest_region"], "shortest_region",
                                                            std::numeric_limits<double>::infinity())
                                                     : kNaN;
    e.splRegion = j.contains("spl_region") ? real(j["spl_region"], "spl_region") : kNaN;
    e.multiFloor = boolean(j, "multi_floor");
    if (j.contains("seed")) {
        if (!j["seed"].is_number_unsigned() && !j["seed"].is_number_integer())
            throw std::invalid_argument("\"seed\" is not an integer");
        e.seed = j["seed"].get<uint64_t>();
    }
    if (j.contains("run_seed") && !j["run_seed"].is_null()) {
        if (!j["run_seed"].is_number_unsigned() && !j["run_seed"].is_number_integer())
            throw std::invalid_argument("\"run_seed\" is not an integer");
        e.runSeed = j["run_seed"].get<uint64_t>();
    }
    e.tau = j.contains("tau") ? real(j["tau"], "tau", 0.3) : 0.3;
    if (j.contains("decisions")) {
        const json& d = j["decisions"];
        if (!d.is_array()) throw std::invalid_argument("\"decisions\" is not an array");
        for (const json& s : d) e.decisions.push_back(parseStep(s));
    }
    if (j.contains("human")) e.human = parseHuman(j["human"]);
    if (j.contains("timing")) {
        const json& t = j["timing"];
        if (!t.is_object()) throw std::invalid_argument("\"timing\" is not an object");
        if (t.contains("decision_ms")) {
            const std::vector<double> ms = reals(t, "decision_ms");
            if (ms.size() != e.decisions.size() && !e.decisions.empty())
                throw std::invalid_argument("\"timing\".\"decision_ms\" has " +
                                            std::to_string(ms.size()) + " values for " +
                                            std::to_string(e.decisions.size()) + " decisions");
            for (size_t k = 0; k < e.decisions.size(); ++k)
                e.decisions[k].info.milliseconds = ms[k];
        }
    }
    return e;
}

std::vector<fs::path> runEpisodeFiles(const fs::path& run) {
    if (!fs::exists(run)) throw UsageError("no such run folder or file: " + run.string());
    if (!fs::is_directory(run)) return {run};
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(run)) {
        const std::string name = entry.path().filename().string();
        if (name.starts_with("episodes") && name.ends_with(".jsonl")) files.push_back(entry.path());
    }
    std::sort(files.begin(), files.end());
    if (files.empty()) throw UsageError(run.string() + " holds no episodes*.jsonl");
    return files;
}

EpisodeFile readEpisodeFile(const fs::path& file, bool withDecisions, bool withCells) {
    EpisodeFile out;
    const JsonLinesRead r = readJsonLines(file, [&](std::string_view line, size_t) {
        Episode e = parseEpisode(line);
        if (!withDecisions) e.decisions.clear();
        if (!withCells)
            for (StepRecord& s : e.decisions) std::vector<CellScore>().swap(s.info.cells);
        out.episodes.push_back(std::move(e));
    });
    out.badLastLine = r.badLastLine;
    out.lastLineProblem = r.lastLineProblem;
    out.goodBytes = r.goodBytes;
    out.blankLines = r.blankLines;
    return out;
}

EpisodeFile resumeEpisodeFile(const fs::path& file, bool withDecisions) {
    EpisodeFile f = readEpisodeFile(file, withDecisions);
    if (f.badLastLine) cutBadLastLine(file, f.goodBytes);
    return f;
}

EpisodeLog::EpisodeLog(const fs::path& file) : writer_(file) {}

void EpisodeLog::append(const Episode& episode) {
    const std::string line = formatEpisode(episode);
    std::lock_guard lock(mutex_);
    writer_.append(line);
}

}  // namespace proreff
