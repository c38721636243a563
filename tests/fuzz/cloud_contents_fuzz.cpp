// libFuzzer target: the contents of a stored feature cloud. The bytes become the synth-dino cloud
// folder (positions.npy, embeddings.npy, viewpoint.npy, camera.npy, meta.json;
// core/features/feature_store.h) of a tiny four-viewpoint building in a temporary folder: NaN,
// infinite and huge positions, zero and non-finite embeddings, viewpoint indices outside
// meta.json, camera bytes past the rig, counts that disagree, wrong dtypes and shapes.
// StoredFeatureCloud must open it or throw DataError; an opened cloud must keep the constructor's
// promises and goes to every consumer that takes a cloud: a SemanticMap (whose add() throws
// UsageError for a non-finite row), cellsOfPoints, cosineToQueryHalf, and, for a 768-wide cloud
// (the text query's width), a SearchWorld in which qf-dino and proreff-nofield run a short
// episode (DataError, or the map's UsageError, are correct outcomes). Nothing may crash, index out
// of bounds or run into UB: run it under ASan/UBSan (scripts/sanitize.sh runs the smoke driver so).
// Run:
//   build-fuzz/tests/cloud_contents_fuzz -max_total_time=60 -max_len=4096
//
// Input: byte 0 the point count n (mod 48); byte 1 flags (see kDino...); byte 2 the small dim
// (1 + low 3 bits) and the map's voxel and floors; byte 3 which file gets a wrong row count,
// byte 4 by how much; then per point 3 position bytes, a viewpoint byte, a camera byte (mod 18,
// or past the rig from 0xF0) and the embedding (one byte per value for a small dim, a row kind
// and a seed byte for 768). Missing bytes read as 0.
#include <unistd.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/errors.h"
#include "core/features/feature_store.h"
#include "core/features/similarity.h"
#include "core/io/float16.h"
#include "core/io/npy.h"
#include "core/search/agent_factory.h"
#include "core/search/cell_points.h"
#include "core/search/search_world.h"
#include "core/search/semantic_map.h"
#include "core/search/simulator.h"
#include "core/world/connectivity.h"
#include "core/world/data_folder.h"

namespace {

namespace fs = std::filesystem;
using namespace proreff;

constexpr uint8_t kDino = 1;             ///< dim 768 (the text query's width), else a small dim
constexpr uint8_t kUnknownId = 2;        ///< meta.json lists an id the graph does not have
constexpr uint8_t kMissingId = 4;        ///< meta.json lists only 3 of the 4 viewpoints
constexpr uint8_t kRowsDisagree = 8;     ///< one array gets another row count
constexpr uint8_t kMetaPoints = 16;      ///< meta.json's point count is off by one
constexpr uint8_t kMetaDim = 32;         ///< meta.json's dim is off by one
constexpr uint8_t kFloat32Emb = 64;      ///< embeddings written as float32
constexpr uint8_t kFlatPositions = 128;  ///< positions written [n, 2]
constexpr int kViewpoints = 4;
constexpr int kDinoDim = 768;

/// Bytes of the input in order; 0 past the end.
class Reader {
  public:
    Reader(const uint8_t* data, size_t size) : data_(data), size_(size) {}
    uint8_t next() { return at_ < size_ ? data_[at_++] : 0; }

  private:
    const uint8_t* data_;
    size_t size_, at_ = 0;
};

float positionOf(uint8_t b) {
    static const float special[16] = {std::numeric_limits<float>::quiet_NaN(),
                                      -std::numeric_limits<float>::quiet_NaN(),
                                      std::numeric_limits<float>::infinity(),
                                      -std::numeric_limits<float>::infinity(),
                                      1e30f,
                                      -1e30f,
                                      FLT_MAX,
                                      -FLT_MAX,
                                      3e9f,
                                      -3e9f,
                                      1e-40f,
                                      -0.0f,
                                      2147483648.0f,
                                      9.3e18f,
                                      -9.3e18f,
                                      0.05f};
    return b >= 0xF0 ? special[b - 0xF0] : float(int(b) - 0x78) * 0.25f;
}

uint16_t halfOf(uint8_t b) {
    static const uint16_t special[8] = {0x7C00, 0xFC00, 0x7E00, 0x0000,
                                        0x8000, 0x7BFF, 0x0001, 0xFBFF};
    return b >= 0xF8 ? special[b - 0xF8] : floatToHalf(float(int(b) - 0x7C) / 64.0f);
}

int32_t viewpointOf(uint8_t b, size_t i, size_t n, int listed) {
    static const int32_t special[16] = {
        -1,         -2, 4, 5, INT32_MIN, INT32_MAX, 1 << 20,       255,
        -(1 << 20), 3,  2, 1, 0,         6,         INT32_MIN + 1, 1000};
    if (b >= 0xF0) return special[b - 0xF0];
    if (b >= 0xE0) return b & 7;
    return int32_t(i * size_t(listed) / std::max<size_t>(n, 1));  // contiguous, like extract
}

/// One embedding row of a 768-wide cloud from a row kind and a seed.
void dinoRow(uint8_t kind, uint8_t seed, uint16_t* row) {
    for (int j = 0; j < kDinoDim; ++j)
        row[j] = floatToHalf(float((j * (kind | 1) + seed * 31) % 61 - 30) / 64.0f);
    switch (kind % 8) {
        case 0:
            std::fill(row, row + kDinoDim, uint16_t(0));
            break;
        case 1:
            std::fill(row, row + kDinoDim, uint16_t(0x0001));
            break;
        case 2:
            row[seed % kDinoDim] = 0x7E00;
            break;
        case 3:
            row[seed % kDinoDim] = 0xFC00;
            break;
        case 4:
            std::fill(row, row + kDinoDim, uint16_t(0x7BFF));
            break;
        default:
            break;
    }
}

/// A data folder with one scan "fz" of four linked viewpoints on two floors, made once.
struct World {
    fs::path root;
    World() {
        root = fs::temp_directory_path() / ("proreff_cloud_fuzz_" + std::to_string(getpid()));
        fs::remove_all(root);
        fs::create_directories(root);
        writeScanList(scanListPath(root), {"fz"});
        const double xyz[kViewpoints][3] = {{0, 0, 1.5}, {4, 0, 1.5}, {4, 4, 1.5}, {0, 4, 4.5}};
        std::vector<Viewpoint> v(kViewpoints);
        for (int i = 0; i < kViewpoints; ++i) {
            v[size_t(i)].id = "v" + std::to_string(i);
            v[size_t(i)].pose.block<3, 1>(0, 3) = Eigen::Vector3d(xyz[i][0], xyz[i][1], xyz[i][2]);
            v[size_t(i)].visible.assign(kViewpoints, false);
            v[size_t(i)].unobstructed.assign(kViewpoints, false);
        }
        for (int i = 0; i + 1 < kViewpoints; ++i) {
            v[size_t(i)].visible[size_t(i + 1)] = v[size_t(i + 1)].visible[size_t(i)] = true;
            v[size_t(i)].unobstructed[size_t(i + 1)] = v[size_t(i + 1)].unobstructed[size_t(i)] =
                true;
        }
        writeConnectivity(connectivityPath(root, "fz"), v);
    }
    ~World() {
        std::error_code ec;
        fs::remove_all(root, ec);
    }
};

void check(bool promise) {
    if (!promise) std::abort();
}

/// Writes the cloud the input describes; returns its folder.
fs::path writeCloud(const World& world, const uint8_t* data, size_t size) {
    Reader in(data, size);
    const size_t n = in.next() % 48;
    const uint8_t flags = in.next();
    const uint8_t small = in.next();
    const uint8_t which = in.next() & 3;
    const int delta = int(int8_t(in.next())) % 4;
    const int dim = flags & kDino ? kDinoDim : 1 + (small & 7);
    std::vector<std::string> ids;
    for (int i = 0; i < kViewpoints - (flags & kMissingId ? 1 : 0); ++i)
        ids.push_back("v" + std::to_string(i));
    if (flags & kUnknownId) ids.push_back("elsewhere");
    const int listed = int(ids.size());

    std::vector<float> positions(3 * n);
    std::vector<int32_t> viewpoints(n);
    std::vector<uint8_t> cameras(n);
    std::vector<uint16_t> embeddings(n * size_t(dim));
    for (size_t i = 0; i < n; ++i) {
        for (int a = 0; a < 3; ++a) positions[3 * i + size_t(a)] = positionOf(in.next());
        viewpoints[i] = viewpointOf(in.next(), i, n, listed);
        const uint8_t camera = in.next();
        cameras[i] = camera >= 0xF0 ? uint8_t(18 + (camera & 0x0F) * 15) : camera % 18;
        uint16_t* row = embeddings.data() + i * size_t(dim);
        if (dim == kDinoDim) {
            const uint8_t kind = in.next();
            dinoRow(kind, in.next(), row);
        } else {
            for (int e = 0; e < dim; ++e) row[e] = halfOf(in.next());
        }
    }
    // Row counts per file: n, or n + delta for the one that disagrees.
    auto rows = [&](uint8_t file) {
        const long r = long(n) + ((flags & kRowsDisagree) && which == file ? delta : 0);
        return size_t(std::max(r, 0L));
    };
    auto resized = [](auto v, size_t count) {
        v.resize(count);
        return v;
    };

    const fs::path dir = featureDir(world.root, "fz", "synth-dino");
    fs::remove_all(dir);
    fs::create_directories(dir);
    const size_t np = rows(0);
    if (flags & kFlatPositions) {
        writeNpy(dir / "positions.npy", DType::F32, {np, 2}, resized(positions, 2 * np).data());
    } else {
        writeNpy(dir / "positions.npy", DType::F32, {np, 3}, resized(positions, 3 * np).data());
    }
    const size_t ne = rows(1), d = size_t(dim);
    const std::vector<uint16_t> e = resized(embeddings, ne * d);
    if (flags & kFloat32Emb) {
        std::vector<float> f(e.size());
        halvesToFloats(e.data(), f.data(), f.size());
        writeNpy(dir / "embeddings.npy", DType::F32, {ne, d}, f.data());
    } else {
        writeNpy(dir / "embeddings.npy", DType::F16, {ne, d}, e.data());
    }
    writeNpy(dir / "viewpoint.npy", DType::I32, {rows(2)}, resized(viewpoints, rows(2)).data());
    writeNpy(dir / "camera.npy", DType::U8, {rows(3)}, resized(cameras, rows(3)).data());
    nlohmann::ordered_json meta;
    meta["format"] = "proreff-features-1";
    meta["encoder"] = "synth-dino";
    meta["dim"] = dim + (flags & kMetaDim ? 1 : 0);
    meta["grid"] = {2, 2};
    meta["points"] = n + (flags & kMetaPoints ? 1 : 0);
    meta["viewpoints"] = ids;
    std::ofstream(dir / "meta.json") << meta.dump();
    return dir;
}

/// The consumers that take the cloud's arrays directly.
void consumeArrays(const StoredFeatureCloud& cloud, uint8_t options) {
    const size_t n = cloud.size();
    const int dim = cloud.dim();
    check(cloud.positions().size() == 3 * n && cloud.embeddings().size() == n * size_t(dim) &&
          cloud.viewpoints().size() == n && cloud.cameras().size() == n);
    for (int32_t v : cloud.viewpoints())
        check(v >= 0 && size_t(v) < cloud.meta().viewpoints.size());
    std::vector<float> row(static_cast<size_t>(dim));
    for (size_t i = 0; i < n; ++i) cloud.embedding(i, row.data());

    SemanticMapOptions mo;
    static const double voxels[4] = {0.0, 0.05, 0.1, 1.0};
    mo.voxel = voxels[(options >> 3) & 3];
    if (options & 32) mo.floorHeights = {0.0, 3.0};
    mo.threads = 1;
    SemanticMap map(dim, mo);
    try {
        map.add(cloud.positions().data(), cloud.embeddings().data(), n);
    } catch (const UsageError&) {  // a non-finite position or a zero / non-finite embedding
    }
    const Eigen::VectorXf query = Eigen::VectorXf::LinSpaced(dim, 1.0f, 2.0f);
    map.setQuery(query);
    map.markVisited(Eigen::Vector3f(0, 0, 1.5f), 0.0);
    for (const MapPointRef p : {map.mostSimilar(), map.mostSimilarUnvisited()}) {
        if (!p.valid()) continue;
        check(size_t(p.cell) < map.cells().size() && p.index >= 0 &&
              p.index < map.cells()[size_t(p.cell)].size());
        map.embedding(p, row.data());
    }
    std::vector<Eigen::Vector3f> centres;
    for (const MapCell& c : map.cells()) centres.push_back(c.center);
    for (int owner : cellsOfPoints(centres, cloud.positions().data(), n, mo.cellSize))
        check(owner >= -1 && owner < int(centres.size()));
    check(cosineToQueryHalf(cloud.embeddings().data(), n, query).size() == n);
}

/// A short episode of each agent that reads the cloud through a SearchWorld.
void runAgents(const World& world) {
    SearchWorldOptions wo;
    wo.encoders = {"synth-dino"};
    wo.goals = false;
    std::unique_ptr<SearchWorld> sw;
    try {
        sw = std::make_unique<SearchWorld>(world.root, "fz", wo);
    } catch (const DataError&) {
        return;
    }
    Challenge challenge;
    challenge.id = "fz-0";
    challenge.scan = "fz";
    challenge.start = "v0";
    challenge.target = "kettle";
    challenge.goals = {"v3"};
    challenge.goalFloors = {1};
    EpisodeOptions eo;
    eo.maxSteps = 4;
    eo.recordCells = false;
    AgentParams params;
    params.threads = 1;
    params.clusters = 3;
    params.clusterIterations = 5;
    params.sphereOffsets = 16;
    for (const char* name : {"qf-dino", "proreff-nofield"}) {
        const std::unique_ptr<Agent> agent = createAgent(name, params);
        try {
            const Episode e = runEpisode(*sw, challenge, *agent, eo);
            check(!e.path.empty());
        } catch (const DataError&) {
        } catch (const UsageError&) {  // the semantic map refusing a non-finite row
        }
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    static const World world;
    const fs::path dir = writeCloud(world, data, size);
    std::unique_ptr<StoredFeatureCloud> cloud;
    try {
        cloud = std::make_unique<StoredFeatureCloud>(dir);
    } catch (const DataError&) {
        return 0;
    }
    consumeArrays(*cloud, size > 2 ? data[2] : 0);
    const bool dino = cloud->dim() == kDinoDim;  // another width has no text query
    cloud.reset();
    if (dino) runAgents(world);
    return 0;
}
