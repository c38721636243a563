#include <gtest/gtest.h>

#include "tests/real_data.h"

#include <cmath>
#include <fstream>
#include <functional>
#include <limits>
#include <nlohmann/json.hpp>

#include "core/errors.h"
#include "core/io/file_bytes.h"
#include "core/world/connectivity.h"
#include "tests/core/world_test_util.h"

using namespace proreff;
using namespace proreff::test;
using nlohmann::json;

namespace {

const std::string kSmallScan = "17DRP5sb8fy";  // 48 viewpoints, 4 excluded

/// A valid 10-viewpoint file written by writeConnectivity (a chain, every other viewpoint linked
/// to the one after next too): the template the error tests break, independent of the real data.
json templateJson() {
    std::vector<Eigen::Vector3d> positions;
    for (int i = 0; i < 10; ++i) positions.emplace_back(2.0 * i, 0.5 * (i % 3), 1.5);
    std::vector<Viewpoint> v = makeViewpoints(positions);
    for (int i = 0; i + 1 < 10; ++i) link(v, i, i + 1);
    for (int i = 0; i + 2 < 10; i += 2) link(v, i, i + 2);
    TempDir dir;
    const auto file = dir.path() / "template_connectivity.json";
    writeConnectivity(file, v);
    return json::parse(readFileBytes(file));
}

/// Writes `text` to a temp file, reads it, and returns the DataError's message ("" if none).
std::string errorOf(const std::string& text, const TempDir& dir) {
    const auto file = dir / "bad_connectivity.json";
    {
        std::ofstream out(file, std::ios::binary);
        out << text;
    }
    try {
        readConnectivity(file);
    } catch (const DataError& e) {
        EXPECT_EQ(e.path(), file.string());
        EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
        return e.problem();
    }
    return "";
}

std::string errorOfJson(const json& j, const TempDir& dir) {
    return errorOf(j.dump(), dir);
}

void expectSame(const std::vector<Viewpoint>& a, const std::vector<Viewpoint>& b) {
    ASSERT_EQ(a.size(), b.size());
    for (size_t i = 0; i < a.size(); ++i) {
        EXPECT_EQ(a[i].id, b[i].id);
        EXPECT_EQ(a[i].pose, b[i].pose) << i;  // bit-exact
        EXPECT_EQ(a[i].included, b[i].included);
        EXPECT_EQ(a[i].height, b[i].height);
        EXPECT_EQ(a[i].visible, b[i].visible);
        EXPECT_EQ(a[i].unobstructed, b[i].unobstructed);
    }
}

}  // namespace

TEST(WorldConnectivity, ReadsRealFileFields) {
    PROREFF_REQUIRE_REAL_DATA();
    const json raw = json::parse(readFileBytes(realConnectivityFile(kSmallScan)));
    const auto viewpoints = readConnectivity(realConnectivityFile(kSmallScan));
    ASSERT_EQ(viewpoints.size(), raw.size());
    int excluded = 0;
    for (size_t i = 0; i < raw.size(); ++i) {
        EXPECT_EQ(viewpoints[i].id, raw[i]["image_id"].get<std::string>());
        for (int k = 0; k < 16; ++k)
            EXPECT_EQ(viewpoints[i].pose(k / 4, k % 4), raw[i]["pose"][k].get<double>());
        EXPECT_EQ(viewpoints[i].position().z(), raw[i]["pose"][11].get<double>());
        EXPECT_EQ(viewpoints[i].height, raw[i]["height"].get<double>());
        EXPECT_EQ(viewpoints[i].unobstructed.size(), raw.size());
        EXPECT_EQ(static_cast<bool>(viewpoints[i].unobstructed[3]),
                  raw[i]["unobstructed"][3].get<bool>());
        excluded += !viewpoints[i].included;
    }
    EXPECT_EQ(excluded, 4);
}

TEST(WorldConnectivity, AllRealFilesLoadWithSymmetricLinks) {
    PROREFF_REQUIRE_REAL_DATA();
    const auto files = realConnectivityFiles();
    ASSERT_EQ(files.size(), 72u);
    for (const auto& file : files) {
        const auto viewpoints = readConnectivity(file);
        ASSERT_GE(viewpoints.size(), 8u) << file;
        for (size_t i = 0; i < viewpoints.size(); ++i)
            for (size_t j = 0; j < viewpoints.size(); ++j)
                ASSERT_EQ(viewpoints[i].unobstructed[j], viewpoints[j].unobstructed[i])
                    << file << " " << i << " " << j;
    }
}

TEST(WorldConnectivity, RoundTripIsExact) {
    PROREFF_REQUIRE_REAL_DATA();
    TempDir dir;
    const auto original = readConnectivity(realConnectivityFile(kSmallScan));
    const auto file = dir / "sub" / "copy_connectivity.json";
    writeConnectivity(file, original);
    const auto back = readConnectivity(file);
    expectSame(original, back);
    EXPECT_EQ(formatConnectivity(back), readFileBytes(file));
    EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir / "sub"), {}), 1)
        << "the temporary file must be gone";
}

TEST(WorldConnectivity, RoundTripKeepsAwkwardValues) {
    auto viewpoints = makeViewpoints({{0.1, -2.0 / 3.0, 1e-17}, {1e6, 3.14159265358979, -0.0}});
    viewpoints[0].id = "quote\"and\\slash\u00e9";
    viewpoints[1].included = false;
    viewpoints[1].height = 1.2345678901234567;
    viewpoints[0].pose(0, 1) = -0.0;
    link(viewpoints, 0, 1);
    TempDir dir;
    writeConnectivity(dir / "a.json", viewpoints);
    expectSame(viewpoints, readConnectivity(dir / "a.json"));
    // overwriting keeps the file whole
    viewpoints.pop_back();
    viewpoints[0].visible = {false};
    viewpoints[0].unobstructed = {false};
    writeConnectivity(dir / "a.json", viewpoints);
    expectSame(viewpoints, readConnectivity(dir / "a.json"));
}

TEST(WorldConnectivity, WriteRejectsWhatWouldNotReadBack) {
    TempDir dir;
    const auto file = dir / "out.json";
    auto good = makeViewpoints({{0, 0, 1.5}, {1, 0, 1.5}});
    std::vector<std::function<void(std::vector<Viewpoint>&)>> breakers = {
        [](auto& v) { v[0].pose(1, 3) = std::nan(""); },
        [](auto& v) { v[1].height = std::numeric_limits<double>::infinity(); },
        [](auto& v) { v[1].id = v[0].id; },
        [](auto& v) { v[0].id.clear(); },
        [](auto& v) { v[0].unobstructed.push_back(true); },
        [](auto& v) { v[1].visible.clear(); },
        [](auto& v) { v[0].pose(3, 0) = 2; },
        [](auto& v) { v[0].pose(0, 3) = -2e6; },
        [](auto& v) { v[1].height = 1e3; },
        [](auto& v) { v.clear(); },
    };
    for (size_t k = 0; k < breakers.size(); ++k) {
        auto bad = good;
        breakers[k](bad);
        try {
            writeConnectivity(file, bad);
            ADD_FAILURE() << "breaker " << k << " was written";
        } catch (const DataError& e) {
            EXPECT_EQ(e.path(), file.string()) << k;
        }
        EXPECT_FALSE(std::filesystem::exists(file)) << k;
    }
}

TEST(WorldConnectivity, SyntaxErrorsNameTheFile) {
    PROREFF_REQUIRE_REAL_DATA();
    TempDir dir;
    const std::string text = readFileBytes(realConnectivityFile(kSmallScan));
    EXPECT_NE(errorOf(text.substr(0, text.size() / 2), dir).find("invalid JSON"),
              std::string::npos);
    EXPECT_NE(errorOf("", dir).find("invalid JSON"), std::string::npos);
    EXPECT_NE(errorOf("[{\"image_id\":\"a\",\"pose\":[NaN]}]", dir).find("invalid JSON"),
              std::string::npos);
    EXPECT_NE(errorOf("[] trailing", dir).find("invalid JSON"), std::string::npos);
    try {
        readConnectivity(dir / "does_not_exist.json");
        ADD_FAILURE();
    } catch (const DataError& e) {
        EXPECT_EQ(e.path(), (dir / "does_not_exist.json").string());
    }
    EXPECT_THROW(readConnectivity(dir.path()), DataError);
}

TEST(WorldConnectivity, StructureErrorsNameFileViewpointAndProblem) {
    TempDir dir;
    EXPECT_NE(errorOfJson(json::object(), dir).find("not a JSON array"), std::string::npos);
    EXPECT_NE(errorOfJson(json::array(), dir).find("no viewpoints"), std::string::npos);
    json withNumber = templateJson();
    withNumber[5] = 42;
    EXPECT_NE(errorOfJson(withNumber, dir).find("viewpoint 5: not a JSON object"),
              std::string::npos);
}

TEST(WorldConnectivity, FieldErrorsNameFileViewpointAndProblem) {
    TempDir dir;
    const json good = templateJson();
    const std::string id7 = good[7]["image_id"];
    struct Case {
        std::function<void(json&)> mutate;
        std::string expected;  ///< substring of the problem
    };
    const double inf = std::numeric_limits<double>::infinity();
    const std::vector<Case> cases = {
        {[](json& j) { j[7].erase("image_id"); }, "viewpoint 7: missing \"image_id\""},
        {[](json& j) { j[7]["image_id"] = 7; }, "viewpoint 7: \"image_id\" is not a string"},
        {[](json& j) { j[7]["image_id"] = ""; }, "viewpoint 7: \"image_id\" is empty"},
        {[](json& j) { j[7]["image_id"] = j[2]["image_id"]; }, "duplicate \"image_id\""},
        {[](json& j) { j[7].erase("pose"); }, id7 + "): missing \"pose\""},
        {[](json& j) { j[7]["pose"].erase(3); }, "\"pose\" is not an array of 16 numbers"},
        {[](json& j) { j[7]["pose"] = "identity"; }, "\"pose\" is not an array of 16 numbers"},
        {[](json& j) { j[7]["pose"][4] = "1"; }, "\"pose\"[4] is not a number"},
        {[](json& j) { j[7]["pose"][4] = nullptr; }, "\"pose\"[4] is not a number"},
        {[inf](json& j) { j[7]["pose"][11] = inf; }, "\"pose\"[11] is not"},  // dumps as null
        {[](json& j) { j[7]["pose"][15] = 0.5; }, "bottom row"},
        {[](json& j) { j[7]["pose"][3] = 3e6; }, "\"pose\"[3] = 3000000 is beyond"},
        {[](json& j) { j[7]["height"] = -250; }, "\"height\" = -250 is beyond"},
        {[](json& j) { j[7].erase("included"); }, "missing \"included\""},
        {[](json& j) { j[7]["included"] = 1; }, "\"included\" is not a boolean"},
        {[](json& j) { j[7].erase("visible"); }, "missing \"visible\""},
        {[](json& j) { j[7]["visible"].erase(0); }, "\"visible\" has 9 entries, expected 10"},
        {[](json& j) { j[7]["unobstructed"].push_back(false); },
         "\"unobstructed\" has 11 entries, expected 10"},
        {[](json& j) { j[7]["unobstructed"] = true; }, "\"unobstructed\" is not an array"},
        {[](json& j) { j[7]["unobstructed"][9] = 0; }, "\"unobstructed\"[9] is not a boolean"},
        {[](json& j) { j[7].erase("height"); }, "missing \"height\""},
        {[](json& j) { j[7]["height"] = "1.5"; }, "\"height\" is not a number"},
        {[](json& j) { j[7]["height"] = json::array(); }, "\"height\" is not a number"},
    };
    for (const Case& c : cases) {
        json bad = good;
        c.mutate(bad);
        const std::string problem = errorOfJson(bad, dir);
        EXPECT_NE(problem.find(c.expected), std::string::npos)
            << "expected \"" << c.expected << "\" in \"" << problem << "\"";
        if (c.expected.find("viewpoint 7") == std::string::npos) {
            EXPECT_NE(problem.find("viewpoint 7 ("), std::string::npos) << problem;
        }
    }
}

TEST(WorldConnectivity, OverflowingNumbersAreRefused) {
    TempDir dir;
    auto withToken = [](const char* key, int index, const std::string& token) {
        json j = templateJson();
        if (index < 0)
            j[7][key] = 98765.25;
        else
            j[7][key][index] = 98765.25;
        std::string text = j.dump();
        text.replace(text.find("98765.25"), 8, token);
        return text;
    };
    // The JSON reader refuses numbers beyond double range; either way the file is named.
    const std::string height = errorOf(withToken("height", -1, "1e999"), dir);
    EXPECT_NE(height.find("overflow"), std::string::npos) << height;
    EXPECT_NE(height.find("1e999"), std::string::npos) << height;
    const std::string pose = errorOf(withToken("pose", 0, "-1e400"), dir);
    EXPECT_NE(pose.find("-1e400"), std::string::npos) << pose;
}

TEST(WorldConnectivity, ParseNamesTheGivenName) {
    try {
        parseConnectivity("[1", "memory:test");
        ADD_FAILURE();
    } catch (const DataError& e) {
        EXPECT_EQ(e.path(), "memory:test");
    }
}
