#include "core/field/ceiling_table.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "core/errors.h"
#include "core/features/text_table.h"
#include "core/io/safetensors.h"

namespace fs = std::filesystem;

namespace proreff {

namespace {

std::string tensorName(const std::string& category, size_t level, const char* part) {
    return category + "/" + std::to_string(level) + "/" + part;
}

std::string metaValue(const std::map<std::string, std::string>& meta, const fs::path& file,
                      const std::string& key) {
    const auto it = meta.find(key);
    if (it == meta.end()) throw DataError(file.string(), "no \"" + key + "\" metadata");
    return it->second;
}

}  // namespace

const std::vector<ClusterSummary>& CeilingTable::of(const std::string& category) const {
    const auto it = levels.find(category);
    if (it != levels.end()) return it->second;
    std::vector<std::string> names;
    for (const auto& [name, summaries] : levels) names.push_back(name);
    throw DataError(file.string(),
                    fmt::format("no samples of '{}' (measured on {}); nearest: {}", category,
                                source, fmt::join(nearestNames(names, category), ", ")));
}

void writeCeilingTable(const fs::path& file, const CeilingTable& table) {
    std::vector<std::vector<float>> storage;
    std::vector<std::pair<std::string, std::vector<size_t>>> shapes;
    std::vector<std::string> categories;
    for (const auto& [category, summaries] : table.levels) {
        if (summaries.size() != table.radii.size())
            throw std::invalid_argument("ceiling table: '" + category +
                                        "' has not one summary per radius");
        categories.push_back(category);
        for (size_t l = 0; l < summaries.size(); ++l) {
            const ClusterSummary& s = summaries[l];
            if (s.centroids.rows() != table.clusters || s.centroids.cols() != table.dim ||
                s.sigma.size() != table.clusters || s.sizes.size() != size_t(table.clusters))
                throw std::invalid_argument("ceiling table: a summary of '" + category +
                                            "' is not clusters x dim");
            const Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> rows =
                s.centroids;
            storage.emplace_back(rows.data(), rows.data() + rows.size());
            shapes.push_back({tensorName(category, l, "centroids"),
                              {size_t(table.clusters), size_t(table.dim)}});
            storage.emplace_back(s.sigma.data(), s.sigma.data() + s.sigma.size());
            shapes.push_back({tensorName(category, l, "sigma"), {size_t(table.clusters)}});
            storage.emplace_back(s.sizes.begin(), s.sizes.end());
            shapes.push_back({tensorName(category, l, "sizes"), {size_t(table.clusters)}});
        }
    }
    std::vector<NamedTensor> tensors;
    for (size_t i = 0; i < storage.size(); ++i)
        tensors.push_back(namedTensor(shapes[i].first, shapes[i].second, storage[i]));
    writeSafeTensors(file, tensors,
                     {{"categories", nlohmann::json(categories).dump()},
                      {"radii", nlohmann::json(table.radii).dump()},
                      {"pairs", nlohmann::json(table.pairs).dump()},
                      {"dim", std::to_string(table.dim)},
                      {"clusters", std::to_string(table.clusters)},
                      {"shell_width", fmt::format("{}", table.shellWidth)},
                      {"encoder", table.encoder},
                      {"source", table.source}});
}

CeilingTable readCeilingTable(const fs::path& file) {
    const SafeTensors st(file);
    const auto& meta = st.metadata();
    CeilingTable t;
    t.file = file;
    std::vector<std::string> categories;
    try {
        categories = nlohmann::json::parse(metaValue(meta, file, "categories"))
                         .get<std::vector<std::string>>();
        t.radii = nlohmann::json::parse(metaValue(meta, file, "radii")).get<std::vector<double>>();
        t.pairs = nlohmann::json::parse(metaValue(meta, file, "pairs"))
                      .get<std::map<std::string, std::vector<size_t>>>();
        t.dim = std::stoi(metaValue(meta, file, "dim"));
        t.clusters = std::stoi(metaValue(meta, file, "clusters"));
        t.shellWidth = std::stod(metaValue(meta, file, "shell_width"));
    } catch (const nlohmann::json::exception& e) {
        throw DataError(file.string(), std::string("malformed metadata: ") + e.what());
    } catch (const std::logic_error&) {
        throw DataError(file.string(), "\"dim\", \"clusters\" or \"shell_width\" is not a number");
    }
    t.encoder = metaValue(meta, file, "encoder");
    t.source = metaValue(meta, file, "source");
    if (t.dim <= 0 || t.clusters <= 0 || t.radii.empty())
        throw DataError(file.string(), "dim, clusters and radii must be positive and non-empty");
    const long k = t.clusters, e = t.dim;
    for (const std::string& category : categories) {
        std::vector<ClusterSummary>& summaries = t.levels[category];
        for (size_t l = 0; l < t.radii.size(); ++l) {
            ClusterSummary s;
            const std::vector<float> c = st.floats(tensorName(category, l, "centroids"), {k, e});
            s.centroids = Eigen::Map<
                const Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
                c.data(), k, e);
            for (Eigen::Index r = 0; r < s.centroids.rows(); ++r)
                if (!(std::abs(s.centroids.row(r).norm() - 1.0f) < 1e-3f))
                    throw DataError(file.string(), tensorName(category, l, "centroids") + " row " +
                                                       std::to_string(r) + " is not of unit norm");
            const std::vector<float> sigma = st.floats(tensorName(category, l, "sigma"), {k});
            s.sigma = Eigen::Map<const Eigen::VectorXf>(sigma.data(), k);
            for (float v : st.floats(tensorName(category, l, "sizes"), {k}))
                s.sizes.push_back(int(std::lround(v)));
            summaries.push_back(std::move(s));
        }
    }
    return t;
}

}  // namespace proreff
