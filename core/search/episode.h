#pragma once
// An episode: what one agent did on one challenge. Written as one JSON line (the README's
// "Episodes" bullet under "Object search"):
//   {"agent","challenge","scan","start","target","goals":[ids],"path":[ids],"path_length",
//    "shortest","steps","success","stop_reason","spl","shortest_region","spl_region",
//    "multi_floor","seed","run_seed",
//    "decisions":[{"step","at","to","passed":[ids],"mode","best_similarity","level",
//                  "level_costs","running_best","chosen_cell","goal_point",
//                  "cells":[{"center","points","visited","score"}],"ms"}],
//    "human":{"participant","declared","declared_at","seconds","moves",
//             "actions":[{"type","s","to","yaw","pitch"}]}}    (human episodes only)
// `path` is every viewpoint passed, start included; `path_length` metres along graph edges;
// `shortest` the graph distance from the start to the nearest goal; spl = success * shortest /
// max(path_length, shortest). The second SPL: `shortest_region` the graph distance to the nearest
// viewpoint where the episode could have succeeded (success_region.h: a goal, or one whose spin
// passes the stop test), spl_region = success * shortest_region / max(path_length,
// shortest_region) <= spl, so a similarity stop far from the goal scores no more than its path.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/search/agent.h"

namespace proreff {

struct StepRecord {
    int step = 0;                     ///< 1-based decision number
    std::string at;                   ///< viewpoint id where the decision was made
    std::string to;                   ///< chosen viewpoint id ("" on stop)
    std::vector<std::string> passed;  ///< viewpoints moved through, `to` included
    DecisionInfo info;
};

/// One action of a human participant, timed from the challenge's start ("human"."actions").
struct HumanStep {
    std::string type;           ///< "move", "look", "found", "give_up"
    double seconds = 0;         ///< wall-clock seconds since the challenge began
    std::string to;             ///< move: the viewpoint moved to
    double yaw = 0, pitch = 0;  ///< look, found: the view direction in degrees
};

/// What only a human episode has ("human" in the JSON; absent for agents). The episode itself
/// is scored by the paper's rule (the first arrival at a goal ends its path); what the
/// participant declared is reported beside it.
struct HumanRecord {
    std::string participant;
    /// "found" ("I found it"), "gave_up", or "" (the step limit ended the challenge first).
    std::string declared;
    std::string declaredAt;  ///< viewpoint of the declaration
    double seconds = 0;      ///< wall-clock seconds from the challenge's start to its end
    int moves = 0;           ///< every move, also those after the scored path ended
    std::vector<HumanStep> actions;
};

struct Episode {
    std::string agent, challenge, scan, start, target;
    std::vector<std::string> goals;
    std::vector<std::string> path;
    double pathLength = 0.0;
    double shortest = 0.0;
    int steps = 0;
    bool success = false;
    /// "goal" (a goal viewpoint reached), "similarity" (tau_stop exceeded), "max_steps",
    /// "agent_stop", "gave_up" (human).
    std::string stopReason;
    double spl = 0.0;
    double shortestRegion = 0.0;  ///< NaN when read from a file without it
    double splRegion = 0.0;       ///< NaN when read from a file without it
    bool multiFloor = false;
    uint64_t seed = 0;  ///< the episode's own seed (episodeSeed of the run seed, challenge, agent)
    /// The run's seed (search --seeds; "run_seed"); absent in older files (then
    /// Benchmark::select recovers it from `seed`).
    std::optional<uint64_t> runSeed;
    /// The exploit threshold the agent ran with (ProReFF's Table II ablation; "tau" in the JSON).
    double tau = 0.3;
    std::vector<StepRecord> decisions;
    std::optional<HumanRecord> human;  ///< human episodes only
};

}  // namespace proreff
