#include "core/features/feature_store.h"

#include <nlohmann/json.hpp>

#include "core/errors.h"
#include "core/features/cloud_check.h"
#include "core/features/encoder_role.h"
#include "core/io/file_bytes.h"
#include "core/io/float16.h"
#include "core/io/output_policy.h"

namespace proreff {

namespace fs = std::filesystem;

fs::path roleFeatureDir(const fs::path& root, const std::string& scan, const std::string& role) {
    const std::string r = roleOf(role);
    if (r.empty())
        throw UsageError("'" + role +
                         "' is not an encoder role; clouds are stored by role (dino, "
                         "clip)");
    return root / scan / "features" / r;
}

fs::path featureDir(const fs::path& root, const std::string& scan, const std::string& role) {
    const fs::path dir = roleFeatureDir(root, scan, role);
    std::error_code ec;
    if (fs::exists(dir, ec) || fs::exists(dir.string() + ".old", ec)) return dir;
    const fs::path legacy = dir.parent_path() / legacyFeatureFolder(dir.filename().string());
    const bool old =
        fs::exists(legacy / "meta.json", ec) || fs::exists(legacy.string() + ".old", ec);
    return old ? legacy : dir;
}

bool recoverCutSwap(const fs::path& dir) {
    std::error_code ec;
    return fs::exists(fs::path(dir.string() + ".old") / "meta.json", ec) && recoverSwappedTree(dir);
}

FeatureCloudWriter::FeatureCloudWriter(const fs::path& dir, FeatureMeta meta)
    : dir_(dir), staging_(dir.string() + ".partial"), meta_(std::move(meta)) {
    if (meta_.role.empty()) meta_.role = roleOf(meta_.encoder);
    recoverCutSwap(dir_);
    checkWriteTree(staging_);
    fs::remove_all(staging_);
    fs::create_directories(staging_);
    const auto dim = static_cast<size_t>(meta_.dim);
    try {  // a full disk can refuse the headers: then no staging folder is left behind
        positions_ = std::make_unique<NpyStreamWriter>(staging_ / "positions.npy", DType::F32,
                                                       std::vector<size_t>{3});
        embeddings_ = std::make_unique<NpyStreamWriter>(staging_ / "embeddings.npy", DType::F16,
                                                        std::vector<size_t>{dim});
        viewpoint_ = std::make_unique<NpyStreamWriter>(staging_ / "viewpoint.npy", DType::I32,
                                                       std::vector<size_t>{});
        camera_ = std::make_unique<NpyStreamWriter>(staging_ / "camera.npy", DType::U8,
                                                    std::vector<size_t>{});
    } catch (...) {
        discardStaging();
        throw;
    }
}

FeatureCloudWriter::~FeatureCloudWriter() {
    if (!finished_) discardStaging();
}

void FeatureCloudWriter::discardStaging() noexcept {
    positions_.reset();  // close the streams before removing their folder
    embeddings_.reset();
    viewpoint_.reset();
    camera_.reset();
    std::error_code ec;
    fs::remove_all(staging_, ec);
}

void FeatureCloudWriter::append(const FeatureCloud& chunk) {
    if (chunk.size() == 0) return;
    if (chunk.dim != meta_.dim)
        throw DataError(dir_.string(), "embedding width " + std::to_string(chunk.dim) +
                                           " does not match the cloud's " +
                                           std::to_string(meta_.dim));
    chunk.checkConsistent(dir_.string());
    positions_->append(chunk.positions.data(), chunk.size());  // Vector3f is 3 packed floats
    embeddings_->append(chunk.embeddings.data(), chunk.size());
    viewpoint_->append(chunk.viewpoint.data(), chunk.size());
    camera_->append(chunk.camera.data(), chunk.size());
    meta_.points += chunk.size();
}

void FeatureCloudWriter::finish() {
    positions_->finish();
    embeddings_->finish();
    viewpoint_->finish();
    camera_->finish();
    nlohmann::ordered_json j;
    j["format"] = "proreff-features-1";
    j["role"] = meta_.role;
    j["encoder"] = meta_.encoder;
    j["encoder_fingerprint"] = meta_.encoderFingerprint;
    j["dim"] = meta_.dim;
    j["grid"] = {meta_.gridRows, meta_.gridCols};
    j["points"] = meta_.points;
    j["viewpoints"] = meta_.viewpoints;
    writeFileAtomic(staging_ / "meta.json", j.dump(1));
    swapTreeIntoPlace(staging_, dir_);
    finished_ = true;
}

FeatureMeta readFeatureMeta(const fs::path& file) {
    const std::string text = readFileBytes(file);
    FeatureMeta m;
    try {
        const auto j = nlohmann::json::parse(text);
        m.encoder = j.at("encoder").get<std::string>();
        m.role = j.contains("role") ? j.at("role").get<std::string>() : roleOf(m.encoder);
        if (j.contains("encoder_fingerprint"))
            m.encoderFingerprint = j.at("encoder_fingerprint").get<std::string>();
        m.dim = j.at("dim").get<int>();
        m.gridRows = j.at("grid").at(0).get<int>();
        m.gridCols = j.at("grid").at(1).get<int>();
        m.points = j.at("points").get<size_t>();
        m.viewpoints = j.at("viewpoints").get<std::vector<std::string>>();
    } catch (const nlohmann::json::exception& e) {
        throw DataError(file.string(), std::string("malformed feature metadata: ") + e.what());
    }
    if (m.dim <= 0) throw DataError(file.string(), "dim must be positive");
    if (!m.role.empty() && roleOf(m.role) != m.role)
        throw DataError(file.string(), "unknown encoder role '" + m.role + "' (roles: dino, clip)");
    return m;
}

StoredFeatureCloud::StoredFeatureCloud(const fs::path& where) : dir_(where) {
    // A swap cut between its renames: read the previous cloud where it is (moving it back is
    // the writer's job; a reader renaming could race an extraction in progress).
    const fs::path old = where.string() + ".old";
    const fs::path dir = !fs::exists(where) && fs::exists(old / "meta.json") ? old : where;
    if (!fs::exists(dir / "meta.json"))
        throw DataError(dir.string(),
                        "no feature cloud here (meta.json missing: run `proreff "
                        "extract`, or an extraction did not finish)");
    meta_ = readFeatureMeta(dir / "meta.json");
    positions_ = readNpy(dir / "positions.npy");
    embeddings_ = readNpy(dir / "embeddings.npy");
    viewpoint_ = readNpy(dir / "viewpoint.npy");
    camera_ = readNpy(dir / "camera.npy");
    const long n = static_cast<long>(meta_.points);
    expectShape(positions_, DType::F32, {n, 3}, "positions");
    expectShape(embeddings_, DType::F16, {n, meta_.dim}, "embeddings");
    expectShape(viewpoint_, DType::I32, {n}, "viewpoint");
    expectShape(camera_, DType::U8, {n}, "camera");
    checkCloudContents(dir, {positions(), embeddings(), meta_.dim, viewpoints(), cameras(),
                             static_cast<int32_t>(meta_.viewpoints.size())});
}

void StoredFeatureCloud::dropResidentPages() const noexcept {
    for (const NpyArray* a : {&positions_, &embeddings_, &viewpoint_, &camera_})
        a->mappedFile().dropResidentPages();
}

void StoredFeatureCloud::embedding(size_t i, float* out) const {
    halvesToFloats(embeddings().data() + i * static_cast<size_t>(meta_.dim), out,
                   static_cast<size_t>(meta_.dim));
}

}  // namespace proreff
