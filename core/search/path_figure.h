#pragma once
// The data of the agent-path figure (GL-free): the cloud the agents accumulated on a challenge,
// its similarity to the target, each agent's path, and the Wasserstein score of every cell at
// each context level of one ProReFF explore decision, mapped onto the cloud's points.
#include <Eigen/Core>
#include <cmath>
#include <string>
#include <vector>

#include "core/features/encoder_role.h"
#include "core/search/episode.h"
#include "core/search/search_world.h"

namespace proreff {

struct PathFigureOptions {
    std::string encoder = kDinoRole;  ///< role of the cloud and similarity space. Default dino.
    double cellSize = 3.0;            ///< the map's cell side (AgentParams::cellSize), m
    /// Points higher than this above the observing camera are left out (ceilings), m. Default 0.6.
    double ceilingCut = 0.6;
};

struct AgentPathLine {
    std::string agent;
    std::vector<Eigen::Vector3f> nodes;  ///< positions of the viewpoints passed, in order
    bool success = false;
    double spl = 0.0, pathLength = 0.0;
};

struct PathFigureData {
    std::vector<Eigen::Vector3f> positions;  ///< every point observed by any episode, once
    std::vector<float> similarity;           ///< cosine to the target's text query, per point
    std::vector<AgentPathLine> paths;        ///< one per episode, in the episodes' order
    Eigen::Vector3f start = Eigen::Vector3f::Zero();
    std::vector<Eigen::Vector3f> goals;
    int scoredStep = 0;  ///< the decision of cellScores (1-based; 0 when there is none)
    /// cellScores[l][i]: score (e.g. Wasserstein D) at level l of the cell holding point i at
    /// that decision; NaN when the cell was not scored (visited, too small, not yet seen).
    std::vector<std::vector<float>> cellScores;
    float scoreMin = 0.f, scoreMax = 1.f;  ///< over every finite cell score
    /// Where that decision was made, and the centre of the cell it chose (NaN when none).
    Eigen::Vector3f scoredAt = Eigen::Vector3f::Constant(NAN);
    Eigen::Vector3f chosenCenter = Eigen::Vector3f::Constant(NAN);
    std::string scoredMode;  ///< that decision's mode
    Eigen::Vector3f boxMin = Eigen::Vector3f::Zero(), boxMax = Eigen::Vector3f::Zero();
};

/// The explore/fallback decision of `episode` with the most scored cells (the last of equal
/// ones); -1 when none holds a cell score.
int mostScoredDecision(const Episode& episode);

/// Builds the figure data from finished episodes of one challenge in `world`. Cell scores come
/// from the first episode of agent `scoringAgent` (none when absent). Throws UsageError when an
/// episode's viewpoint is not in the world's graph or no episode observed a point.
PathFigureData buildPathFigureData(const SearchWorld& world, const Challenge& challenge,
                                   const std::vector<Episode>& episodes,
                                   const std::string& scoringAgent = "proreff",
                                   const PathFigureOptions& options = {});

}  // namespace proreff
