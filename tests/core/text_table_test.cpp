// Text-embedding tables (core/features/text_table.h): a table round-trips, every bad table is
// refused naming its file and the first bad name or row, and an unknown word lists the nearest.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "core/errors.h"
#include "core/features/text_table.h"
#include "core/io/safetensors.h"
#include "tests/common/scratch_dir.h"

using namespace proreff;
namespace fs = std::filesystem;

namespace {

class TextTableTest : public test::ScratchDirTest {
  protected:
    TextTable table(int n = 3, int dim = 4) const {
        TextTable t;
        t.role = "clip";
        t.encoder = "test";
        const std::vector<std::string> words{"kettle", "cup", "towel", "teddy bear"};
        for (int i = 0; i < n; ++i) t.names.push_back(words[size_t(i)]);
        t.embeddings = Eigen::MatrixXf::Zero(n, dim);
        for (int i = 0; i < n; ++i) t.embeddings(i, i % dim) = 1.f;
        return t;
    }
    /// Writes a table file by hand (as a user's Python would), bypassing writeTextTable's checks.
    fs::path raw(const std::vector<float>& values, size_t n, size_t dim, const std::string& names) {
        const fs::path f = file("raw.safetensors");
        writeSafeTensors(f, {namedTensor("embeddings", {n, dim}, values)}, {{"names", names}});
        return f;
    }
    std::string problem(const fs::path& f, int dim = 0) {
        try {
            readTextTable(f, dim);
        } catch (const DataError& e) {
            EXPECT_EQ(e.path(), f.string());
            return e.problem();
        }
        return {};
    }
};

}  // namespace

TEST_F(TextTableTest, RoundTripsAndAnswersQueries) {
    const fs::path f = textTablePath(dir_, "clip");
    EXPECT_EQ(f, dir_ / "text" / "clip.safetensors");
    writeTextTable(f, table());
    const TextTable back = readTextTable(f, 4);
    EXPECT_EQ(back.role, "clip");
    EXPECT_EQ(back.encoder, "test");
    EXPECT_EQ(back.names, table().names);
    EXPECT_TRUE(back.embeddings.isApprox(table().embeddings));
    EXPECT_FLOAT_EQ(back.query("cup")(1), 1.f);
    try {
        back.query("kettel");
        FAIL() << "an unknown word was answered";
    } catch (const UsageError& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("unknown word 'kettel' in the clip text table"), std::string::npos) << m;
        EXPECT_NE(m.find("nearest: kettle"), std::string::npos) << m;
    }
}

TEST_F(TextTableTest, BadTablesAreRefusedNamingTheProblem) {
    const std::string names = R"(["kettle","cup"])";
    std::vector<float> unit{1, 0, 0, 0, 0, 1, 0, 0};
    EXPECT_EQ(problem(raw(unit, 2, 4, names)), "");
    EXPECT_NE(problem(raw(unit, 2, 4, names), 768).find("4 wide, the role's cloud is 768"),
              std::string::npos);
    EXPECT_NE(problem(raw(unit, 2, 4, R"(["kettle","kettle"])")).find("'kettle' appears twice"),
              std::string::npos);
    EXPECT_NE(problem(raw(unit, 2, 4, R"(["kettle"])")).find("1 names but 2 embedding rows"),
              std::string::npos);
    EXPECT_NE(problem(raw(unit, 2, 4, "kettle,cup")).find("not a JSON list"), std::string::npos);
    EXPECT_NE(problem(raw(unit, 2, 4, R"(["kettle",""])")).find("name 1 is empty"),
              std::string::npos);
    std::vector<float> scaled = unit;
    scaled[5] = 2;
    EXPECT_NE(problem(raw(scaled, 2, 4, names)).find("row 1 ('cup') has norm 2.0000"),
              std::string::npos);
    std::vector<float> nan = unit;
    nan[2] = std::nanf("");
    EXPECT_NE(problem(raw(nan, 2, 4, names)).find("row 0 ('kettle') holds NaN"), std::string::npos);
    const fs::path noNames = file("nonames.safetensors");
    writeSafeTensors(noNames, {namedTensor("embeddings", {2, 4}, unit)});
    EXPECT_NE(problem(noNames).find("no \"names\" metadata"), std::string::npos);
    EXPECT_THROW(writeTextTable(file("w.safetensors"),
                                [] {
                                    TextTable t;
                                    t.names = {"a"};
                                    t.embeddings =
                                        Eigen::MatrixXf::Constant(1, 3, 1.f);  // norm sqrt(3)
                                    return t;
                                }()),
                 std::invalid_argument);
}

TEST(TextTableNearest, OrdersByEditDistance) {
    const std::vector<std::string> near = nearestNames({"towel", "tv", "table", "bed"}, "tabl", 2);
    ASSERT_EQ(near.size(), 2u);
    EXPECT_EQ(near.front(), "table");
    EXPECT_EQ(nearestNames({"b", "a"}, "c", 5), (std::vector<std::string>{"b", "a"}))
        << "ties keep the table's order";
    EXPECT_TRUE(nearestNames({}, "x").empty());
}
