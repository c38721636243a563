#include "core/features/text_table.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <set>

#include "core/errors.h"
#include "core/io/safetensors.h"

namespace proreff {
namespace fs = std::filesystem;

namespace {

constexpr double kUnitTolerance = 1e-3;

size_t editDistance(const std::string& a, const std::string& b) {
    std::vector<size_t> row(b.size() + 1);
    for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (size_t i = 1; i <= a.size(); ++i) {
        size_t diagonal = row[0];
        row[0] = i;
        for (size_t j = 1; j <= b.size(); ++j) {
            const size_t up = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
            diagonal = up;
        }
    }
    return row[b.size()];
}

/// The first problem of a table ("" when none): names, shape, finite unit rows, width.
std::string problemOf(const std::vector<std::string>& names, const Eigen::MatrixXf& e,
                      int expectedDim) {
    if (names.empty()) return "holds no names";
    if (size_t(e.rows()) != names.size())
        return fmt::format("has {} names but {} embedding rows", names.size(), e.rows());
    std::set<std::string> seen;
    for (size_t i = 0; i < names.size(); ++i) {
        if (names[i].empty()) return fmt::format("name {} is empty", i);
        if (!seen.insert(names[i]).second)
            return fmt::format("the name '{}' appears twice (rows {} and more)", names[i], i);
    }
    if (expectedDim > 0 && e.cols() != expectedDim)
        return fmt::format("its embeddings are {} wide, the role's cloud is {} wide (E)", e.cols(),
                           expectedDim);
    for (Eigen::Index r = 0; r < e.rows(); ++r) {
        if (!e.row(r).allFinite())
            return fmt::format("row {} ('{}') holds NaN or infinity", r, names[size_t(r)]);
        const double norm = e.row(r).norm();
        if (std::abs(norm - 1.0) > kUnitTolerance)
            return fmt::format("row {} ('{}') has norm {:.4f}, not a unit vector", r,
                               names[size_t(r)], norm);
    }
    return {};
}

}  // namespace

Eigen::VectorXf TextTable::query(const std::string& name) const {
    const auto it = std::find(names.begin(), names.end(), name);
    if (it != names.end()) return embeddings.row(it - names.begin()).transpose();
    throw UsageError(fmt::format("unknown word '{}' in the {} text table ({}); nearest: {}", name,
                                 role, source.string(),
                                 fmt::join(nearestNames(names, name), ", ")));
}

fs::path textTablePath(const fs::path& data, const std::string& role) {
    return data / "text" / (role + ".safetensors");
}

TextTable readTextTable(const fs::path& file, int expectedDim) {
    const SafeTensors st(file);
    TextTable t;
    t.source = file;
    const auto& meta = st.metadata();
    const auto names = meta.find("names");
    if (names == meta.end())
        throw DataError(file.string(), "no \"names\" metadata (a JSON list of the row names)");
    try {
        t.names = nlohmann::json::parse(names->second).get<std::vector<std::string>>();
    } catch (const nlohmann::json::exception& e) {
        throw DataError(file.string(),
                        std::string("\"names\" is not a JSON list of strings: ") + e.what());
    }
    if (const auto r = meta.find("role"); r != meta.end()) t.role = r->second;
    if (const auto e = meta.find("encoder"); e != meta.end()) t.encoder = e->second;
    if (!st.has("embeddings")) throw DataError(file.string(), "no \"embeddings\" tensor");
    const TensorView view = st.tensor("embeddings");
    if (view.shape.size() != 2) throw DataError(file.string(), "\"embeddings\" must be [N, E]");
    const std::vector<float> values =
        st.floats("embeddings", {long(view.shape[0]), long(view.shape[1])});
    t.embeddings =
        Eigen::Map<const Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
            values.data(), Eigen::Index(view.shape[0]), Eigen::Index(view.shape[1]));
    if (const std::string p = problemOf(t.names, t.embeddings, expectedDim); !p.empty())
        throw DataError(file.string(), p);
    return t;
}

void writeTextTable(const fs::path& file, const TextTable& t) {
    if (const std::string p = problemOf(t.names, t.embeddings, 0); !p.empty())
        throw std::invalid_argument("text table " + file.string() + " " + p);
    const Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> rows = t.embeddings;
    const std::vector<float> values(rows.data(), rows.data() + rows.size());
    writeSafeTensors(
        file, {namedTensor("embeddings", {size_t(rows.rows()), size_t(rows.cols())}, values)},
        {{"names", nlohmann::json(t.names).dump()}, {"role", t.role}, {"encoder", t.encoder}});
}

std::vector<std::string> nearestNames(const std::vector<std::string>& names,
                                      const std::string& word, size_t k) {
    std::vector<std::pair<size_t, size_t>> ranked;  // (distance, index)
    for (size_t i = 0; i < names.size(); ++i) ranked.push_back({editDistance(names[i], word), i});
    std::stable_sort(ranked.begin(), ranked.end());
    std::vector<std::string> out;
    for (size_t i = 0; i < ranked.size() && i < k; ++i) out.push_back(names[ranked[i].second]);
    return out;
}

}  // namespace proreff
