#include "core/world/connectivity.h"

#include <fmt/format.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <unordered_set>

#include "core/errors.h"
#include "core/io/file_bytes.h"

namespace proreff {

namespace {

using nlohmann::json;

/// Sanity bounds that keep every distance computed from a pose finite and meaningful.
constexpr double kMaxCoordinate = 1e6;
constexpr double kMaxHeight = 100;

/// "viewpoint 3 (abc)" or "viewpoint 3" before the id is known.
std::string where(size_t index, const std::string& id) {
    return id.empty() ? fmt::format("viewpoint {}", index)
                      : fmt::format("viewpoint {} ({})", index, id);
}

/// nlohmann's messages start with "[json.exception.parse_error.101] "; keep what follows.
std::string jsonMessage(const std::exception& e) {
    std::string message = e.what();
    if (!message.empty() && message.front() == '[') {
        const size_t close = message.find("] ");
        if (close != std::string::npos) message.erase(0, close + 2);
    }
    return message;
}

const json& field(const json& object, const char* key, const std::string& name,
                  const std::string& at) {
    auto it = object.find(key);
    if (it == object.end()) throw DataError(name, fmt::format("{}: missing \"{}\"", at, key));
    return *it;
}

std::vector<bool> boolArray(const json& object, const char* key, size_t expected,
                            const std::string& name, const std::string& at) {
    const json& value = field(object, key, name, at);
    if (!value.is_array())
        throw DataError(name, fmt::format("{}: \"{}\" is not an array", at, key));
    if (value.size() != expected)
        throw DataError(name, fmt::format("{}: \"{}\" has {} entries, expected {} (one per "
                                          "viewpoint of the file)",
                                          at, key, value.size(), expected));
    std::vector<bool> out(expected);
    for (size_t j = 0; j < expected; ++j) {
        if (!value[j].is_boolean())
            throw DataError(name, fmt::format("{}: \"{}\"[{}] is not a boolean", at, key, j));
        out[j] = value[j].get<bool>();
    }
    return out;
}

Eigen::Matrix4d poseOf(const json& object, const std::string& name, const std::string& at) {
    const json& value = field(object, "pose", name, at);
    if (!value.is_array() || value.size() != 16)
        throw DataError(name, fmt::format("{}: \"pose\" is not an array of 16 numbers", at));
    Eigen::Matrix4d pose;
    for (int k = 0; k < 16; ++k) {
        const json& entry = value[k];
        if (!entry.is_number())
            throw DataError(name, fmt::format("{}: \"pose\"[{}] is not a number", at, k));
        const double x = entry.get<double>();
        if (!std::isfinite(x))
            throw DataError(name, fmt::format("{}: \"pose\"[{}] is not finite", at, k));
        if (std::abs(x) > kMaxCoordinate)
            throw DataError(name, fmt::format("{}: \"pose\"[{}] = {} is beyond {} m", at, k, x,
                                              kMaxCoordinate));
        pose(k / 4, k % 4) = x;
    }
    const Eigen::RowVector4d bottom(0, 0, 0, 1);
    if ((pose.row(3) - bottom).cwiseAbs().maxCoeff() > 1e-6)
        throw DataError(name, fmt::format("{}: \"pose\" bottom row is not 0 0 0 1", at));
    return pose;
}

/// The checks that parseConnectivity makes on its output, applied before writing.
void checkWritable(const std::vector<Viewpoint>& viewpoints, const std::string& name) {
    const size_t n = viewpoints.size();
    if (n == 0) throw DataError(name, "no viewpoints to write");
    std::unordered_set<std::string> ids;
    for (size_t i = 0; i < n; ++i) {
        const Viewpoint& v = viewpoints[i];
        const std::string at = where(i, v.id);
        if (v.id.empty()) throw DataError(name, at + ": empty image_id");
        if (!ids.insert(v.id).second)
            throw DataError(name, fmt::format("{}: duplicate image_id", at));
        if (!v.pose.allFinite()) throw DataError(name, at + ": pose is not finite");
        if (v.pose.cwiseAbs().maxCoeff() > kMaxCoordinate)
            throw DataError(name, fmt::format("{}: pose entries beyond {} m", at, kMaxCoordinate));
        if ((v.pose.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).cwiseAbs().maxCoeff() > 1e-6)
            throw DataError(name, at + ": pose bottom row is not 0 0 0 1");
        if (!std::isfinite(v.height)) throw DataError(name, at + ": height is not finite");
        if (std::abs(v.height) > kMaxHeight)
            throw DataError(name, fmt::format("{}: height beyond {} m", at, kMaxHeight));
        if (v.visible.size() != n || v.unobstructed.size() != n)
            throw DataError(name, fmt::format("{}: visible/unobstructed have {}/{} entries, "
                                              "expected {}",
                                              at, v.visible.size(), v.unobstructed.size(), n));
    }
}

void appendBools(std::string& out, const std::vector<bool>& values) {
    out += '[';
    for (size_t j = 0; j < values.size(); ++j) {
        if (j) out += ',';
        out += values[j] ? "true" : "false";
    }
    out += ']';
}

}  // namespace

std::vector<Viewpoint> parseConnectivity(std::string_view text, const std::string& name) {
    json root;
    try {
        root = json::parse(text.begin(), text.end());
    } catch (const json::exception& e) {
        throw DataError(name, "invalid JSON: " + jsonMessage(e));
    }
    if (!root.is_array()) throw DataError(name, "not a JSON array of viewpoints");
    const size_t n = root.size();
    if (n == 0) throw DataError(name, "holds no viewpoints");

    std::vector<Viewpoint> out(n);
    std::unordered_set<std::string> ids;
    try {
        for (size_t i = 0; i < n; ++i) {
            const json& object = root[i];
            if (!object.is_object())
                throw DataError(name, fmt::format("{}: not a JSON object", where(i, "")));
            Viewpoint& v = out[i];
            const json& id = field(object, "image_id", name, where(i, ""));
            if (!id.is_string())
                throw DataError(name,
                                fmt::format("{}: \"image_id\" is not a string", where(i, "")));
            v.id = id.get<std::string>();
            if (v.id.empty())
                throw DataError(name, fmt::format("{}: \"image_id\" is empty", where(i, "")));
            const std::string at = where(i, v.id);
            if (!ids.insert(v.id).second)
                throw DataError(name, fmt::format("{}: duplicate \"image_id\"", at));

            v.pose = poseOf(object, name, at);
            const json& included = field(object, "included", name, at);
            if (!included.is_boolean())
                throw DataError(name, fmt::format("{}: \"included\" is not a boolean", at));
            v.included = included.get<bool>();
            v.visible = boolArray(object, "visible", n, name, at);
            v.unobstructed = boolArray(object, "unobstructed", n, name, at);
            const json& height = field(object, "height", name, at);
            if (!height.is_number())
                throw DataError(name, fmt::format("{}: \"height\" is not a number", at));
            v.height = height.get<double>();
            if (!std::isfinite(v.height))
                throw DataError(name, fmt::format("{}: \"height\" is not finite", at));
            if (std::abs(v.height) > kMaxHeight)
                throw DataError(name, fmt::format("{}: \"height\" = {} is beyond {} m", at,
                                                  v.height, kMaxHeight));
        }
    } catch (const json::exception& e) {
        throw DataError(name, "unexpected JSON content: " + jsonMessage(e));
    }
    return out;
}

std::vector<Viewpoint> readConnectivity(const std::filesystem::path& file) {
    return parseConnectivity(readFileBytes(file), file.string());
}

std::string formatConnectivity(const std::vector<Viewpoint>& viewpoints, const std::string& name) {
    checkWritable(viewpoints, name);
    std::string out;
    out.reserve(viewpoints.size() * (viewpoints.size() * 12 + 300));
    out += '[';
    for (size_t i = 0; i < viewpoints.size(); ++i) {
        const Viewpoint& v = viewpoints[i];
        if (i) out += ',';
        out += "{\"image_id\":";
        try {
            out += json(v.id).dump();
        } catch (const json::exception& e) {
            throw DataError(name, where(i, "") + ": image_id is not valid UTF-8");
        }
        out += ",\"pose\":[";
        for (int k = 0; k < 16; ++k) {
            if (k) out += ',';
            out += fmt::format("{}", v.pose(k / 4, k % 4));
        }
        out +=
            v.included ? "],\"included\":true,\"visible\":" : "],\"included\":false,\"visible\":";
        appendBools(out, v.visible);
        out += ",\"unobstructed\":";
        appendBools(out, v.unobstructed);
        out += fmt::format(",\"height\":{}}}", v.height);
    }
    out += ']';
    return out;
}

void writeConnectivity(const std::filesystem::path& file,
                       const std::vector<Viewpoint>& viewpoints) {
    writeFileAtomic(file, formatConnectivity(viewpoints, file.string()));
}

}  // namespace proreff
