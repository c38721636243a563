#include "core/search/challenge_io.h"

#include <nlohmann/json.hpp>
#include <set>

#include "core/errors.h"
#include "core/io/file_bytes.h"

namespace proreff {

using nlohmann::json;

namespace {

std::string requireString(const json& j, const char* key) {
    const auto it = j.find(key);
    if (it == j.end() || !it->is_string() || it->get<std::string>().empty())
        throw std::invalid_argument(std::string("\"") + key + "\" must be a non-empty string");
    return it->get<std::string>();
}

Challenge parseChallenge(const json& j) {
    if (!j.is_object()) throw std::invalid_argument("not an object");
    Challenge c;
    c.id = requireString(j, "id");
    c.scan = requireString(j, "scan");
    c.start = requireString(j, "start");
    c.target = requireString(j, "target");
    const auto goals = j.find("goals");
    if (goals == j.end() || !goals->is_array() || goals->empty())
        throw std::invalid_argument("\"goals\" must be a non-empty array of viewpoint ids");
    for (const json& g : *goals) {
        if (!g.is_string() || g.get<std::string>().empty())
            throw std::invalid_argument("\"goals\" holds a value that is not a viewpoint id");
        c.goals.push_back(g.get<std::string>());
    }
    const auto multi = j.find("multi_floor");
    if (multi != j.end()) {
        if (!multi->is_boolean()) throw std::invalid_argument("\"multi_floor\" must be a bool");
        c.multiFloor = multi->get<bool>();
    }
    const auto start = j.find("start_floor");
    if (start != j.end()) {
        if (!start->is_number_integer())
            throw std::invalid_argument("\"start_floor\" must be an integer");
        c.startFloor = start->get<int>();
    }
    const auto floors = j.find("goal_floors");
    if (floors != j.end()) {
        if (!floors->is_array() || floors->size() != c.goals.size())
            throw std::invalid_argument("\"goal_floors\" must hold one integer per goal");
        for (const json& f : *floors) {
            if (!f.is_number_integer())
                throw std::invalid_argument("\"goal_floors\" must hold integers");
            c.goalFloors.push_back(f.get<int>());
        }
    } else {
        c.goalFloors.assign(c.goals.size(), 0);
    }
    c.floorsRecorded = start != j.end() && floors != j.end();
    const auto share = j.find("success_share");
    if (share != j.end()) {
        if (!share->is_number() || !(share->get<double>() >= 0 && share->get<double>() <= 1))
            throw std::invalid_argument("\"success_share\" must be a number in [0, 1]");
        c.successShare = share->get<double>();
    }
    return c;
}

}  // namespace

ChallengeSet parseChallenges(std::string_view text, const std::string& name) {
    json j;
    try {
        j = json::parse(text);
    } catch (const json::exception& e) {
        throw DataError(name, std::string("not valid JSON: ") + e.what());
    }
    if (!j.is_object() || !j.contains("format") || j["format"] != "proreff-challenges")
        throw DataError(name, "not a challenge file (\"format\" must be \"proreff-challenges\")");
    if (!j.contains("version") || j["version"] != 1)
        throw DataError(name, "unsupported version (expected 1)");
    ChallengeSet set;
    try {
        set.data = j.value("data", "");
        set.split = j.value("split", "");
        set.seed = j.value("seed", uint64_t(0));
    } catch (const json::exception& e) {
        throw DataError(name, std::string("bad header field: ") + e.what());
    }
    const auto list = j.find("challenges");
    if (list == j.end() || !list->is_array())
        throw DataError(name, "\"challenges\" must be an array");
    if (list->empty()) throw DataError(name, "holds no challenges (\"challenges\" is empty)");
    std::set<std::string> ids;
    for (size_t i = 0; i < list->size(); ++i) {
        const json& entry = (*list)[i];
        std::string label = "challenge " + std::to_string(i);
        if (entry.is_object() && entry.contains("id") && entry["id"].is_string())
            label += " (" + entry["id"].get<std::string>() + ")";
        try {
            Challenge c = parseChallenge(entry);
            if (!ids.insert(c.id).second) throw std::invalid_argument("the id repeats");
            set.challenges.push_back(std::move(c));
        } catch (const std::exception& e) {
            throw DataError(name, label + ": " + e.what());
        }
    }
    return set;
}

ChallengeSet readChallenges(const std::filesystem::path& file) {
    return parseChallenges(readFileBytes(file), file.string());
}

std::string formatChallenges(const ChallengeSet& set) {
    json list = json::array();
    for (const Challenge& c : set.challenges) {
        json one = {{"id", c.id},
                    {"scan", c.scan},
                    {"start", c.start},
                    {"target", c.target},
                    {"goals", c.goals},
                    {"multi_floor", c.multiFloor},
                    {"start_floor", c.startFloor},
                    {"goal_floors", c.goalFloors}};
        if (c.successShare >= 0) one["success_share"] = c.successShare;
        list.push_back(std::move(one));
    }
    const json j = {{"format", "proreff-challenges"},
                    {"version", 1},
                    {"data", set.data},
                    {"split", set.split},
                    {"seed", set.seed},
                    {"challenges", list}};
    return j.dump(1) + "\n";
}

void writeChallenges(const std::filesystem::path& file, const ChallengeSet& set) {
    writeFileAtomic(file, formatChallenges(set));
}

}  // namespace proreff
