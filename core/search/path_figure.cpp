#include "core/search/path_figure.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/errors.h"
#include "core/search/cell_points.h"

namespace proreff {

namespace {

int nodeOrThrow(const SearchWorld& world, const std::string& id, const std::string& agent) {
    const int node = world.graph().nodeOf(id);
    if (node < 0)
        throw UsageError("path figure: " + agent + "'s viewpoint " + id + " is not in " +
                         world.scan());
    return node;
}

Eigen::Vector3f nodePosition(const SearchWorld& world, int node) {
    return world.graph().position(node).cast<float>();
}

}  // namespace

int mostScoredDecision(const Episode& episode) {
    int best = -1;
    size_t bestCount = 0;
    for (size_t d = 0; d < episode.decisions.size(); ++d) {
        const DecisionInfo& info = episode.decisions[d].info;
        if (info.mode != "explore" && info.mode != "fallback") continue;
        const size_t scored = size_t(std::count_if(info.cells.begin(), info.cells.end(),
                                                   [](auto& c) { return !c.score.empty(); }));
        if (scored > 0 && scored >= bestCount) {
            bestCount = scored;
            best = static_cast<int>(d);
        }
    }
    return best;
}

PathFigureData buildPathFigureData(const SearchWorld& world, const Challenge& challenge,
                                   const std::vector<Episode>& episodes,
                                   const std::string& scoringAgent,
                                   const PathFigureOptions& options) {
    PathFigureData out;
    const StoredFeatureCloud& cloud = world.cloud(options.encoder);
    const auto positions = cloud.positions();
    const std::span<const float> similarity = world.similarities(options.encoder, challenge.target);

    std::vector<char> observed(size_t(world.graph().nodeCount()), 0);
    for (const Episode& e : episodes) {
        AgentPathLine line;
        line.agent = e.agent;
        line.success = e.success;
        line.spl = e.spl;
        line.pathLength = e.pathLength;
        for (const std::string& id : e.path) {
            const int node = nodeOrThrow(world, id, e.agent);
            line.nodes.push_back(nodePosition(world, node));
            observed[size_t(node)] = 1;
        }
        out.paths.push_back(std::move(line));
    }
    out.start = nodePosition(world, nodeOrThrow(world, challenge.start, "the challenge"));
    for (const std::string& g : challenge.goals)
        out.goals.push_back(nodePosition(world, nodeOrThrow(world, g, "the challenge")));

    for (int node = 0; node < world.graph().nodeCount(); ++node) {
        if (!observed[size_t(node)]) continue;
        const float top = nodePosition(world, node).z() + float(options.ceilingCut);
        const PointRange r = world.observation(options.encoder, node);
        for (size_t i = r.begin; i < r.end; ++i) {
            const Eigen::Vector3f p(positions[3 * i], positions[3 * i + 1], positions[3 * i + 2]);
            if (p.z() > top) continue;
            out.positions.push_back(p);
            out.similarity.push_back(similarity[i]);
        }
    }
    if (out.positions.empty())
        throw UsageError("path figure: no episode of " + challenge.id + " observed a point");
    out.boxMin = out.boxMax = out.positions.front();
    for (const Eigen::Vector3f& p : out.positions) {
        out.boxMin = out.boxMin.cwiseMin(p);
        out.boxMax = out.boxMax.cwiseMax(p);
    }

    const auto scorer = std::find_if(episodes.begin(), episodes.end(),
                                     [&](const Episode& e) { return e.agent == scoringAgent; });
    if (scorer == episodes.end()) return out;
    const int d = mostScoredDecision(*scorer);
    if (d < 0) return out;
    const StepRecord& step = scorer->decisions[size_t(d)];
    out.scoredStep = step.step;
    out.scoredMode = step.info.mode;
    out.scoredAt = nodePosition(world, nodeOrThrow(world, step.at, scoringAgent));
    const int chosen = step.info.chosenCell;
    if (chosen >= 0 && size_t(chosen) < step.info.cells.size())
        out.chosenCenter = step.info.cells[size_t(chosen)].center;
    float lo = std::numeric_limits<float>::infinity(), hi = -lo;
    for (const CellScore& c : step.info.cells)
        for (double s : c.score)
            if (std::isfinite(s)) {
                lo = std::min(lo, float(s));
                hi = std::max(hi, float(s));
            }
    if (lo <= hi) {
        out.scoreMin = lo;
        out.scoreMax = hi > lo ? hi : lo + 1e-3f;
    }
    const std::vector<int> owner =
        cellsOfPoints(cellCentres(step.info.cells), out.positions, options.cellSize);
    out.cellScores = pointCellScores(step.info.cells, owner, scoreLevels(step.info.cells));
    return out;
}

}  // namespace proreff
