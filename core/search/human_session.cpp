#include "core/search/human_session.h"

#include <fmt/core.h>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <nlohmann/json.hpp>

#include "core/errors.h"
#include "core/io/file_bytes.h"
#include "core/io/json_lines.h"

namespace proreff {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

void apply(HumanProgress& p, const HumanAction& a) {
    auto fail = [&](const std::string& why) {
        throw std::invalid_argument("\"" + a.type + "\" " + why);
    };
    if (a.type == "start") {
        if (p.started()) fail("after the session started");
        if (a.participant.empty()) fail("without a participant");
        p.participant = a.participant;
        p.seed = a.seed;
        p.challenges = a.challenges;
        return;
    }
    if (!p.started()) fail("before \"start\"");
    if (a.type == "resume") return;
    if (a.type == "challenge") {
        if (p.inChallenge) fail("while challenge " + p.challenge + " is not done");
        if (p.finished()) fail("after every assigned challenge ended");
        if (a.challenge != p.challenges[size_t(p.completed)])
            fail("'" + a.challenge + "' is not the next assigned one ('" +
                 p.challenges[size_t(p.completed)] + "')");
        p.inChallenge = true;
        p.gaveUp = false;
        p.found = false;
        p.looked = false;
        p.yaw = p.pitch = 0;
        p.challenge = a.challenge;
        p.current = a.start;
        p.steps = 0;
    } else if (a.type == "move") {
        if (!p.inChallenge) fail("outside a challenge");
        if (p.gaveUp || p.found) fail(p.gaveUp ? "after \"give_up\"" : "after \"found\"");
        if (a.from != p.current) fail("from '" + a.from + "', not the current '" + p.current + "'");
        p.current = a.to;
        ++p.steps;
    } else if (a.type == "look" || a.type == "found") {
        if (!p.inChallenge) fail("outside a challenge");
        if (p.gaveUp || p.found) fail(p.gaveUp ? "after \"give_up\"" : "after \"found\"");
        p.found = a.type == "found";
        p.looked = true;
        p.yaw = a.yaw;
        p.pitch = a.pitch;
    } else if (a.type == "give_up") {
        if (!p.inChallenge) fail("outside a challenge");
        if (p.gaveUp || p.found) fail(p.gaveUp ? "twice" : "after \"found\"");
        p.gaveUp = true;
    } else if (a.type == "done") {
        if (!p.inChallenge) fail("outside a challenge");
        p.inChallenge = false;
        ++p.completed;
    } else {
        fail("is not an action type");
    }
}

}  // namespace

std::string isoTimestampNow() {
    const auto now = std::chrono::system_clock::now();
    const std::time_t seconds = std::chrono::system_clock::to_time_t(now);
    const auto ms =
        std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count() %
        1000;
    std::tm utc{};
    gmtime_r(&seconds, &utc);
    char buffer[32];
    std::strftime(buffer, sizeof buffer, "%Y-%m-%dT%H:%M:%S", &utc);
    return fmt::format("{}.{:03d}Z", buffer, int(ms));
}

double isoSeconds(const std::string& t) {
    std::tm utc{};
    int consumed = 0;
    if (std::sscanf(t.c_str(), "%4d-%2d-%2dT%2d:%2d:%2d%n", &utc.tm_year, &utc.tm_mon, &utc.tm_mday,
                    &utc.tm_hour, &utc.tm_min, &utc.tm_sec, &consumed) != 6 ||
        consumed != 19)
        throw std::invalid_argument("'" + t + "' is not an ISO 8601 UTC time");
    double fraction = 0;
    size_t k = 19;
    if (k < t.size() && t[k] == '.') {
        double scale = 0.1;
        for (++k; k < t.size() && std::isdigit(static_cast<unsigned char>(t[k])); ++k) {
            fraction += scale * (t[k] - '0');
            scale /= 10;
        }
    }
    if (k + 1 != t.size() || t[k] != 'Z')
        throw std::invalid_argument("'" + t + "' is not an ISO 8601 UTC time");
    utc.tm_year -= 1900;
    utc.tm_mon -= 1;
    return double(timegm(&utc)) + fraction;
}

std::string HumanProgress::nextChallenge() const {
    if (inChallenge) return challenge;
    if (!started() || finished()) return "";
    return challenges[size_t(completed)];
}

std::string formatHumanAction(const HumanAction& a) {
    json j{{"type", a.type}, {"t", a.time}};
    if (a.type == "start") {
        j["participant"] = a.participant;
        j["seed"] = a.seed;
        j["challenges"] = a.challenges;
    } else if (a.type == "challenge") {
        j["id"] = a.challenge;
        j["start"] = a.start;
    } else if (a.type == "move") {
        j["from"] = a.from;
        j["to"] = a.to;
    } else if (a.type == "look" || a.type == "found") {
        j["yaw"] = a.yaw;
        j["pitch"] = a.pitch;
    } else if (a.type == "done") {
        j["success"] = a.success;
    }
    return j.dump();
}

HumanAction parseHumanAction(std::string_view line) {
    json j;
    try {
        j = json::parse(line);
    } catch (const json::exception& e) {
        throw std::invalid_argument(std::string("not valid JSON (") + e.what() + ")");
    }
    if (!j.is_object()) throw std::invalid_argument("not a JSON object");
    HumanAction a;
    a.type = jsonText(j, "type");
    a.time = jsonText(j, "t");
    if (a.type == "start") {
        a.participant = jsonText(j, "participant");
        const json& seed = jsonField(j, "seed");
        if (!seed.is_number_unsigned()) throw std::invalid_argument("\"seed\" is not an unsigned");
        a.seed = seed.get<uint64_t>();
        const json& ids = jsonField(j, "challenges");
        if (!ids.is_array()) throw std::invalid_argument("\"challenges\" is not an array");
        for (const json& id : ids) {
            if (!id.is_string()) throw std::invalid_argument("\"challenges\" holds a non-string");
            a.challenges.push_back(id.get<std::string>());
        }
    } else if (a.type == "challenge") {
        a.challenge = jsonText(j, "id");
        a.start = jsonText(j, "start");
    } else if (a.type == "move") {
        a.from = jsonText(j, "from");
        a.to = jsonText(j, "to");
    } else if (a.type == "look" || a.type == "found") {
        for (auto [key, field] : {std::pair{"yaw", &a.yaw}, std::pair{"pitch", &a.pitch}}) {
            const json& v = jsonField(j, key);
            if (!v.is_number() || !std::isfinite(v.get<double>()))
                throw std::invalid_argument(std::string("\"") + key + "\" is not a number");
            *field = v.get<double>();
        }
    } else if (a.type == "done") {
        const json& s = jsonField(j, "success");
        if (!s.is_boolean()) throw std::invalid_argument("\"success\" is not a boolean");
        a.success = s.get<bool>();
    } else if (a.type != "give_up" && a.type != "resume") {
        throw std::invalid_argument("unknown action type '" + a.type + "'");
    }
    return a;
}

double challengeSeconds(const std::vector<HumanAction>& actions, size_t upTo) {
    if (upTo >= actions.size()) return 0;
    size_t begin = upTo + 1;
    while (begin > 0 && actions[begin - 1].type != "challenge") --begin;
    if (begin == 0) return 0;
    const double begun = isoSeconds(actions[begin - 1].time);
    double dead = 0;
    for (size_t k = begin; k <= upTo; ++k)
        if (actions[k].type == "resume")
            dead += isoSeconds(actions[k].time) - isoSeconds(actions[k - 1].time);
    return isoSeconds(actions[upTo].time) - begun - dead;
}

HumanProgress replayHumanSession(const std::vector<HumanAction>& actions) {
    HumanProgress p;
    for (size_t k = 0; k < actions.size(); ++k) {
        try {
            apply(p, actions[k]);
        } catch (const std::invalid_argument& e) {
            throw std::invalid_argument("action " + std::to_string(k + 1) + ": " + e.what());
        }
    }
    return p;
}

HumanSessionFile readHumanSession(const fs::path& file) {
    HumanSessionFile out;
    std::vector<size_t> lineOf;
    const JsonLinesRead r = readJsonLines(file, [&](std::string_view line, size_t lineNumber) {
        out.actions.push_back(parseHumanAction(line));
        lineOf.push_back(lineNumber);
    });
    out.badLastLine = r.badLastLine;
    out.lastLineProblem = r.lastLineProblem;
    out.goodBytes = r.goodBytes;
    HumanProgress p;
    for (size_t k = 0; k < out.actions.size(); ++k) {
        try {
            apply(p, out.actions[k]);
        } catch (const std::invalid_argument& e) {
            throw DataError(file.string(), "line " + std::to_string(lineOf[k]) + ": " + e.what());
        }
    }
    return out;
}

HumanSession::HumanSession(const fs::path& file) : path_(file) {
    if (file.has_parent_path()) fs::create_directories(file.parent_path());
    lock_.emplace(file.string() + ".lock", file.string(), "another studio");
    HumanSessionFile f = readHumanSession(file);
    if (f.badLastLine) {
        cutBadLastLine(file, f.goodBytes);
        repaired_ = f.lastLineProblem;
    }
    actions_ = std::move(f.actions);
    std::error_code ec;
    openedEmpty_ = actions_.empty() && fs::exists(file, ec);
    progress_ = replayHumanSession(actions_);
    writer_.emplace(file);
}

HumanSession::~HumanSession() {
    writer_.reset();
}

void HumanSession::append(HumanAction action) {
    action.time = isoTimestampNow();
    HumanProgress next = progress_;
    try {
        apply(next, action);
    } catch (const std::invalid_argument& e) {
        throw UsageError(path_.string() + ": " + e.what());
    }
    writer_->append(formatHumanAction(action));
    actions_.push_back(std::move(action));
    progress_ = std::move(next);
}

void HumanSession::start(const std::string& participant, uint64_t seed,
                         const std::vector<std::string>& challenges) {
    HumanAction a;
    a.type = "start";
    a.participant = participant;
    a.seed = seed;
    a.challenges = challenges;
    append(std::move(a));
}

void HumanSession::beginChallenge(const std::string& id, const std::string& startViewpoint) {
    HumanAction a;
    a.type = "challenge";
    a.challenge = id;
    a.start = startViewpoint;
    append(std::move(a));
}

void HumanSession::move(const std::string& from, const std::string& to) {
    HumanAction a;
    a.type = "move";
    a.from = from;
    a.to = to;
    append(std::move(a));
}

void HumanSession::look(double yaw, double pitch) {
    appendDirection("look", yaw, pitch);
}

void HumanSession::found(double yaw, double pitch) {
    appendDirection("found", yaw, pitch);
}

void HumanSession::appendDirection(const std::string& type, double yaw, double pitch) {
    HumanAction a;
    a.type = type;
    a.yaw = yaw;
    a.pitch = pitch;
    append(std::move(a));
}

void HumanSession::giveUp() {
    HumanAction a;
    a.type = "give_up";
    append(std::move(a));
}

void HumanSession::resume() {
    HumanAction a;
    a.type = "resume";
    append(std::move(a));
}

void HumanSession::done(bool success) {
    HumanAction a;
    a.type = "done";
    a.success = success;
    append(std::move(a));
}

}  // namespace proreff
