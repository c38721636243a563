#pragma once
// The one Agent interface, stepped alike by the batch benchmark, the studio's side-by-side view
// and the human-baseline mode. An episode is: reset(); then, for every newly visited viewpoint,
// observe(node) (its 360-degree spin); then decide(current) -> the next viewpoint or stop. The
// simulator (simulator.h) moves the agent along the graph's shortest path to the chosen viewpoint
// and calls observe() for every new viewpoint passed on the way (only for the destination under
// EpisodeOptions::observe = Destination).
#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/search/challenge.h"

namespace proreff {

class SearchWorld;

/// What an agent reports about one decision, for the episode log and the studio's inspector.
/// Fields an agent does not use keep their defaults.
struct CellScore {
    Eigen::Vector3f center = Eigen::Vector3f::Zero();  ///< cell centre, world frame
    int points = 0;
    bool visited = false;
    std::vector<double> score;  ///< per context level (ProReFF: Wasserstein D); empty if unscored
};

struct DecisionInfo {
    std::string mode;                 ///< "exploit", "explore", "fallback", "greedy", "frontier",
                                      ///< "random", "traverse", "human", "stop"
    double bestSimilarity = 0.0;      ///< max similarity of the agent's map to the query
    int level = -1;                   ///< context level chosen (ProReFF), -1 if none
    std::vector<double> levelCosts;   ///< best cost per level at this step
    std::vector<double> runningBest;  ///< running-best cost per level
    int chosenCell = -1;              ///< index into cells, -1 if none
    std::vector<CellScore> cells;     ///< every cell considered (may be empty)
    Eigen::Vector3f goalPoint = Eigen::Vector3f::Constant(NAN);  ///< the point aimed at, if any
    double milliseconds = 0.0;                                   ///< wall time of decide()
};

struct Decision {
    int target = -1;  ///< graph node to go to; -1 with stop = true ends the episode
    bool stop = false;
    DecisionInfo info;
};

/// Per-episode context handed to reset(). The world outlives the episode.
struct EpisodeContext {
    const SearchWorld* world = nullptr;
    const Challenge* challenge = nullptr;
    int startNode = -1;
    uint64_t seed = 0;  ///< for agents that draw random numbers (derived from --seed + challenge)
};

class Agent {
  public:
    virtual ~Agent() = default;
    /// One of knownAgentNames() (or "human").
    virtual std::string name() const = 0;
    /// Forgets everything of a previous episode.
    virtual void reset(const EpisodeContext& context) = 0;
    /// The 360-degree spin at a newly visited graph node.
    virtual void observe(int node) = 0;
    /// The next graph node to travel to (any node; the simulator follows the shortest path), or
    /// stop. Choosing the current node or an unreachable node counts as a wasted step.
    virtual Decision decide(int current) = 0;
};

}  // namespace proreff
