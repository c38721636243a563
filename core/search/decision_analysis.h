#pragma once
// Where the decisions of an agent go across floors, from the decision logs of its episodes
// (episode.h), for `proreff decisions`. Each decision has a *floor relation*: the target is on
// the agent's floor (a floor of one of the episode's goal viewpoints, a *target floor*, is the
// floor of the viewpoint the decision is made from) or on another floor. Per agent (and per tau
// of the agents that take one, agentUsesTau of benchmark_plan.h) and per relation: the decisions
// by mode and by context level, and how often the goal point and the destination lie on a target
// floor; over the multi-floor episodes, the decisions made before the agent first stands on a
// target floor. The figures depend only on the set of episodes added, not on their order.
#include <Eigen/Core>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/search/episode.h"

namespace proreff {

class SearchWorld;

/// The floors of one building, as a decision's figures need them.
struct BuildingFloors {
    std::map<std::string, int> viewpoints;  ///< floor of each graph viewpoint id (0 = lowest)
    std::vector<double> grounds;            ///< ground z per floor (floorGrounds, ascending)
    double slack = 0.3;                     ///< a point this far below a floor's ground is on it

    /// The floor of viewpoint `id`; -1 when it is not a viewpoint of the graph.
    int viewpointFloor(const std::string& id) const;
    /// The floor of a 3D point: floorAtHeight(grounds, p.z(), slack) (floor_grounds.h), the
    /// floor the ProReFF agent's semantic map puts it on.
    int pointFloor(const Eigen::Vector3f& p) const;
};

/// The floors of `world`'s graph: each node's floor (SearchWorld::floors) and the grounds of
/// floorGrounds() from the nodes' camera z, as the ProReFF agent computes them (the defaults are
/// AgentParams' cameraHeight and floorSlack).
BuildingFloors buildingFloors(const SearchWorld& world, double cameraHeight = 1.5,
                              double slack = 0.3);

/// buildingFloors() of DATA/<scan> opened with no feature cloud and no goal derivation (only the
/// connectivity file and the .house are read). Throws what SearchWorld throws: UsageError for a
/// scan the data folder does not list, DataError naming a missing or corrupt file.
BuildingFloors loadBuildingFloors(const std::filesystem::path& data, const std::string& scan,
                                  double cameraHeight = 1.5, double slack = 0.3);

/// The figures of one floor relation's decisions.
struct RelationFigures {
    int decisions = 0;
    std::map<std::string, int> modes;  ///< decisions per DecisionInfo::mode ("" if not recorded)
    std::map<int, int> levels;         ///< decisions per DecisionInfo::level (-1 = none)
    int goalPoints = 0;                ///< decisions with a finite DecisionInfo::goalPoint
    int goalPointsOnTarget = 0;        ///< ... whose goal point lies on a target floor
    int destinations = 0;              ///< decisions with a destination (`to`; not stops)
    int destinationsOnTarget = 0;      ///< ... whose destination lies on a target floor
};

/// How long the multi-floor episodes took to reach a target floor.
struct FloorReach {
    int episodes = 0;  ///< multi-floor episodes (the episode's multi_floor flag)
    /// Per multi-floor episode that stood on a target floor at some point: the decisions made
    /// until then (the number of the decision whose move first passed a viewpoint on a target
    /// floor; 0 for a start on one), ascending.
    std::vector<int> steps;

    int reached() const { return static_cast<int>(steps.size()); }
    int never() const { return episodes - reached(); }
    /// never() / episodes; NaN without multi-floor episodes.
    double neverShare() const;
    /// Mean and median of `steps` (the median of an even count: the mean of the middle two);
    /// NaN when no episode reached a target floor.
    double meanSteps() const;
    double medianSteps() const;
};

/// One row: an agent (at one tau).
struct AgentDecisions {
    std::string agent;
    std::optional<double> tau;  ///< set for the agents that take one (agentUsesTau)
    int episodes = 0;
    RelationFigures targetFloor;  ///< decisions made on a target floor
    RelationFigures otherFloor;   ///< decisions made on another floor
    FloorReach reach;
};

/// The share part / whole; NaN when whole is 0.
double decisionShare(int part, int whole);

/// Accumulates episodes into rows.
class DecisionAnalysis {
  public:
    /// Adds every decision of `episode`, whose building's floors are `floors`. The target floors
    /// are the floors of the episode's goals; a decision's floor is that of its `at`; its
    /// destination is `to`; it reaches the viewpoints of `passed`. Throws DataError(source, ...)
    /// naming the episode and the viewpoint when its start, a goal, or an `at`, `to` or `passed`
    /// viewpoint of a decision is not a viewpoint of `floors` (a data folder that does not match
    /// the run); nothing of the episode is added then.
    void add(const Episode& episode, const BuildingFloors& floors, const std::string& source);

    /// Rows in Table I's order of agents (knownAgentNames, then other names sorted, "human"
    /// last), each agent's taus ascending. Empty when nothing was added.
    std::vector<AgentDecisions> rows() const;

    /// Episodes whose multi_floor flag disagrees with `floors` (no goal on the start's floor).
    /// The flag is what the SPL tables split on, so it is the one used; a disagreement means
    /// the floors changed since the challenges were made.
    int multiFloorMismatches() const { return multiFloorMismatches_; }

  private:
    std::map<std::pair<std::string, double>, AgentDecisions> rows_;
    int multiFloorMismatches_ = 0;
};

/// Markdown: per row a table of the figures, the two floor relations side by side, and a line
/// on the multi-floor episodes' reach. Percentages with one decimal; "-" where NaN.
std::string formatDecisionsMarkdown(const std::vector<AgentDecisions>& rows);

/// JSON: {"format":"proreff-decisions","version":1,"agents":[{"agent","label","tau" (null for
/// agents without one),"episodes","target_floor":R,"other_floor":R,"multi_floor":{"episodes",
/// "reached","never","never_share","steps_mean","steps_median","steps":[..]}}]}, where R =
/// {"decisions","modes":{mode:{"count","share"}},"levels":{"<level>":{"count","share"}},
/// "goal_point":{"finite","on_target_floor","share"},"destination":{"count","on_target_floor",
/// "share"}}; shares are fractions, NaN as null.
std::string formatDecisionsJson(const std::vector<AgentDecisions>& rows);

}  // namespace proreff
