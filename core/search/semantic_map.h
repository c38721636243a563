#pragma once
// The agent's building-level semantic map: the points of every observation (position + unit
// embedding, float16), merged per voxel, grouped into cells, with visited marking and a
// similarity cache for one query.
//
// Voxels: a point falls in voxel floor(p / voxel) (per axis, from the position it arrives with).
// The first point of a voxel creates a map point; later ones merge into it: the stored direction
// is the normalised sum of the merged embeddings (= the normalised mean; the sum's norm is kept
// so the running mean stays exact up to float16 rounding of the direction), the position is the
// mean of the merged positions, count the number merged. voxel = 0 keeps every point.
//
// Floors and cells: with floorHeights (the z of each floor's ground, ascending) a point's floor
// is the highest k with z >= floorHeights[k] - floorSlack (0 below them all) and its cell is
// (floor(x / cellSize), floor(y / cellSize), floor): a cellSize square column of one storey.
// Without floorHeights cells are cubes (floor(x / s), floor(y / s), floor(z / s)). A map point
// stays in the cell of its voxel's first point. Cells are numbered in order of creation.
//
// Visits: markVisited(v, h) visits every point p (now and added later) with a horizontal
// distance |p.xy - v.xy| <= visitRadius on the viewpoint's floor: with floorHeights, the same
// floor as the height h; without, floorHeight - floorSlack <= p.z < floorHeight + storeyHeight.
// A merged point is tested at its current (mean) position whenever it changes; once visited it
// stays visited. A cell is visited when its visited points >= cellVisitedShare * its points.
//
// Versions: a cell's version increases (once per add() call) when points are added to it or
// merged into it; visiting does not change it (clusterings depend on the embeddings only).
//
// Similarity: after setQuery(q), every point's cosine similarity to q (computed from the stored
// float16 direction, so it equals a full rescan exactly) is kept, updated as points arrive or
// merge, with each cell's maximum over all and over unvisited points (refreshed when a visit
// marks points); bestSimilarity() and bestUnvisitedSimilarity() never rescan the map.
#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <unordered_map>
#include <vector>

#include "core/util/flat_u64_map.h"
#include "core/util/growable_buffer.h"

namespace proreff {

struct SemanticMapOptions {
    double voxel = 0.10;               ///< metres; 0 keeps every point. Default 0.10.
    double cellSize = 3.0;             ///< metres. Default 3.
    double visitRadius = 1.5;          ///< metres, horizontal. Default 1.5.
    double cellVisitedShare = 0.8;     ///< Default 0.8.
    std::vector<double> floorHeights;  ///< ground z of each floor, ascending; empty: cube cells
    double floorSlack = 0.3;           ///< points this far below a floor's ground count as on it
    double storeyHeight = 2.5;         ///< visit height above the floor without floorHeights
    int threads = 0;  ///< workers of the similarity scan and of add(); 0 = all. Default 0.
};

/// A point of the map: cell index and index inside the cell.
struct MapPointRef {
    int cell = -1;
    int index = -1;
    bool valid() const { return cell >= 0; }
};

/// One cell: its points (structure of arrays, point i at [i]) and derived state.
struct MapCell {
    Eigen::Vector3i key = Eigen::Vector3i::Zero();  ///< (ix, iy, floor or iz)
    Eigen::Vector3f center = Eigen::Vector3f::Zero();
    std::vector<float> positions;         ///< 3 per point
    GrowableBuffer<uint16_t> embeddings;  ///< E per point, float16 unit directions
    std::vector<float> sumNorm;           ///< |sum of merged embeddings|
    std::vector<uint32_t> counts;         ///< points merged
    std::vector<uint8_t> visited;
    std::vector<float> similarity;  ///< to the query (empty without one)
    std::vector<int> visits;        ///< indices of the visits that reach this cell
    int visitedCount = 0;
    uint64_t version = 0;
    float maxSimilarity = -std::numeric_limits<float>::infinity();
    int argMax = -1;
    float maxUnvisited = -std::numeric_limits<float>::infinity();  ///< over unvisited points
    int argMaxUnvisited = -1;

    int size() const { return static_cast<int>(counts.size()); }
    Eigen::Map<const Eigen::Vector3f> position(int i) const {
        return Eigen::Map<const Eigen::Vector3f>(positions.data() + 3 * size_t(i));
    }
};

class SemanticMap {
  public:
    /// Throws UsageError when dim < 1 or an option is out of range (cellSize <= 0, voxel < 0,
    /// visitRadius < 0, share outside [0, 1], floorHeights not ascending).
    SemanticMap(int dim, SemanticMapOptions options = {});

    int dim() const { return dim_; }
    const SemanticMapOptions& options() const { return options_; }

    /// Adds n points: positions (3n floats), embeddings (n x dim float16 rows, need not be
    /// exactly unit). Throws UsageError naming the row for a non-finite position or an embedding
    /// of zero or non-finite norm (nothing of that call is added then).
    void add(const float* positions, const uint16_t* embeddings, size_t n);
    /// Marks the points around a visited viewpoint (camera position; floor ground height).
    void markVisited(const Eigen::Vector3f& viewpoint, double floorHeight);

    /// Sets the query (normalised here) and computes every point's similarity. Throws UsageError
    /// when its size is not dim or its norm is zero.
    void setQuery(const Eigen::VectorXf& query);
    bool hasQuery() const { return query_.size() > 0; }
    const Eigen::VectorXf& query() const { return query_; }
    /// Max similarity over the map; -inf when empty or without a query.
    float bestSimilarity() const;
    /// The most similar point (lowest cell, then index, on ties); invalid when none.
    MapPointRef mostSimilar() const;
    /// The same two over unvisited points only (the agent's s* and p*): -inf / invalid when
    /// every point is visited.
    float bestUnvisitedSimilarity() const;
    MapPointRef mostSimilarUnvisited() const;

    const std::vector<MapCell>& cells() const { return cells_; }
    bool cellVisited(int cell) const;
    /// Floor index of a height (0 without floorHeights).
    int floorOf(double z) const;
    /// Cell key of a position.
    Eigen::Vector3i cellKey(const Eigen::Vector3f& p) const;

    size_t size() const { return points_; }        ///< map points
    size_t addedPoints() const { return added_; }  ///< points passed to add()
    size_t visitedPoints() const;
    /// Bytes held by the points, cells and voxel index (allocated capacity).
    size_t memoryBytes() const;

    /// The stored embedding of a point as floats (dim values).
    void embedding(MapPointRef p, float* out) const;

    /// Observations of at least this many points spread their cells over the map's threads.
    static constexpr size_t kParallelAddPoints = 2048;

  private:
    struct Visit {
        Eigen::Vector2f xy;
        int floor;
        double floorHeight;
    };
    /// An observed point of add() as its cell takes it: merged into point `index`, or the new
    /// point numbered `index`.
    struct Arrival {
        uint32_t point;
        int index;
        bool fresh;
    };
    /// add()'s work in one cell: its arrivals in order.
    void addToCell(MapCell& c, const std::vector<Arrival>& arrivals, const float* positions,
                   const uint16_t* embeddings) const;
    int cellFor(const Eigen::Vector3f& p);
    bool reaches(const Visit& v, const Eigen::Vector3f& p) const;
    void refreshMax(MapCell& c) const;
    float similarityOf(const uint16_t* half, std::vector<float>& scratch) const;
    bool cellInReach(const Visit& v, const Eigen::Vector3i& key) const;

    int dim_;
    SemanticMapOptions options_;
    std::vector<MapCell> cells_;
    std::unordered_map<uint64_t, int> cellIndex_;
    FlatU64Map<MapPointRef> voxelIndex_;
    std::vector<Visit> visits_;
    Eigen::VectorXf query_;
    size_t points_ = 0, added_ = 0;
};

}  // namespace proreff
