// proreff query: f(q, v) of a trained field for one query embedding and many offsets, as .npy.
#include <fmt/core.h>

#include <cmath>
#include <filesystem>

#include "app/commands.h"
#include "core/errors.h"
#include "core/field/field_io.h"
#include "core/io/npy.h"
#include "core/io/output_policy.h"

namespace proreff::app {
namespace {

namespace fs = std::filesystem;

struct QueryOptions {
    fs::path model, query, offsets, out;
};

std::string shapeText(const std::vector<size_t>& shape) {
    std::string s = "[";
    for (size_t i = 0; i < shape.size(); ++i) s += (i ? ", " : "") + std::to_string(shape[i]);
    return s + "]";
}

constexpr double kMaxOffset = 1000;  ///< metres

std::vector<float> finiteFloats(const NpyArray& a) {
    std::vector<float> v = a.toFloats();
    for (float x : v)
        if (!std::isfinite(x)) throw DataError(a.source(), "holds NaN or inf");
    return v;
}

/// "<dir>/MU.var.npy" beside "<dir>/MU.npy".
fs::path variancepath(const fs::path& out) {
    fs::path p = out;
    if (p.extension() == ".npy") p.replace_extension();
    p += ".var.npy";
    return p;
}

void run(const QueryOptions& o) {
    declareInputFile(o.model, "the model");
    declareInputFile(o.query, "the query");
    declareInputFile(o.offsets, "the offsets");
    claimOutput(o.out, "--out");
    claimOutput(variancepath(o.out), "--out (its .var.npy)");
    const LoadedField model = loadField(o.model);
    const int dim = model.field.embeddingDim();
    const NpyArray q = readNpy(o.query, false);
    const auto& qs = q.shape();
    const bool qOk = (qs.size() == 1 && qs[0] == size_t(dim)) ||
                     (qs.size() == 2 && qs[0] == 1 && qs[1] == size_t(dim));
    if (!qOk) {
        throw DataError(o.query.string(),
                        fmt::format("query has shape {}, but the model {} "
                                    "expects [{}] or [1, {}] (E={})",
                                    shapeText(qs), o.model.string(), dim, dim, dim));
    }
    const std::vector<float> qv = finiteFloats(q);
    double norm = 0;
    for (float x : qv) norm += double(x) * x;
    if (!(std::sqrt(norm) > 1e-6))
        throw DataError(o.query.string(), "the query is all zeros (an embedding is a unit vector)");
    const NpyArray v = readNpy(o.offsets, false);
    if (v.shape().size() != 2 || v.shape()[1] != 3) {
        throw DataError(o.offsets.string(),
                        "offsets have shape " + shapeText(v.shape()) + ", expected [n, 3]");
    }
    const std::vector<float> vv = finiteFloats(v);
    const long n = long(v.shape()[0]);
    const Eigen::Matrix3Xf offsets = Eigen::Map<const Eigen::Matrix3Xf>(vv.data(), 3, n);
    for (long k = 0; k < n; ++k)
        if (offsets.col(k).norm() > kMaxOffset)
            throw DataError(o.offsets.string(),
                            fmt::format("offset {} is {:g} m long; offsets must be within {:g} m "
                                        "(a field is trained on offsets inside a building)",
                                        k, offsets.col(k).norm(), kMaxOffset));
    Eigen::MatrixXf mu;
    Eigen::VectorXf var;
    if (n > 0) {
        model.field.predict(qv.data(), offsets, mu, var);
    } else {
        mu.resize(dim, 0);
        var.resize(0);
    }
    if (!mu.allFinite() || !var.allFinite())
        throw DataError(o.model.string(), "the field's prediction is not finite for this query");
    // The variance first: if the mean then fails, the variance goes too (both or neither).
    const fs::path varPath = variancepath(o.out);
    writeNpy(varPath, {size_t(n)}, std::span<const float>(var.data(), size_t(var.size())));
    try {
        writeNpy(o.out, {size_t(n), size_t(dim)},
                 std::span<const float>(mu.data(), size_t(mu.size())));
    } catch (...) {
        try {
            removeOutputFile(varPath);
        } catch (const DataError&) {  // the first failure is the one to report
        }
        throw;
    }
    fmt::print("{} offsets: mu [{}, {}] -> {}, sigma^2 [{}] -> {}\n", n, n, dim, o.out.string(), n,
               varPath.string());
}

void setup(CLI::App& root) {
    auto o = std::make_shared<QueryOptions>();
    auto* cmd = root.add_subcommand("query", "Query a trained field: mu and sigma^2 of f(q, v)");
    cmd->add_option("--model", o->model, "Field (.safetensors)")->required();
    cmd->add_option("--query", o->query, "Query embedding q (.npy, [E] or [1, E])")->required();
    cmd->add_option("--offsets", o->offsets, "Offsets v (.npy, [n, 3], metres)")->required();
    cmd->add_option("--out", o->out, "mu (.npy, float32 [n, E]); sigma^2 goes to <out>.var.npy")
        ->required();
    cmd->callback([o] { run(*o); });
}

}  // namespace
PROREFF_VERB(query, setup);
}  // namespace proreff::app
