#pragma once
// The paper's agent (README, "Object search"), and two controls that measure what its field
// earns: the same agent and planner with only the level summaries P_l changed.
//   proreff          P_l = the field's predictions for the text query q (the method);
//   proreff-blind    P_l = the field's predictions for one query-blind q-bar, the normalised mean
//                    text embedding of the data's own target names (DataProfile::targetNames;
//                    on Matterport data the building's target categories): the field's context
//                    prior without the query (what a field that ignores its query would give);
//   proreff-nofield  P_l = K copies of q itself with sigma 0, at every level: a cell's cost is the
//                    mean angle of its clusters to the query plus their mean spread, i.e. cells
//                    scored by similarity to the text query alone. Needs no field.
// and two ceilings that measure what a perfect field would earn (core/search/shell_samples.h):
//   proreff-empirical P_l = the summaries of the embeddings found at distance ~r_l from the
//                    target category's instances in the train split (params.empiricalTable,
//                    written by `proreff ceiling`): what a perfect field trained there predicts
//   proreff-gt       the same measured in the test building itself (a cheating ceiling).
// A target with fewer than K samples at some level gets proreff-nofield's summaries (a field
// never shown it in context has nothing to add), said once per process and target.
// Exploit (s* > tau) uses the text query in all three. Implementation and its documentation:
// proreff_agent.cpp and the planner it wraps.
#include <memory>

#include "core/cluster/cluster_summary.h"
#include "core/search/agent.h"
#include "core/search/agent_params.h"

namespace proreff {

enum class FieldUse { Query, Blind, None, Empirical, Truth };

/// Loads params.model (Query, Blind) or params.empiricalTable (Empirical). Throws UsageError when
/// the file is not given or the table's radii or K differ from params', DataError naming the file
/// when it is missing, unreadable or its embedding width is not the DINO encoder's (768).
std::unique_ptr<Agent> createProreffAgent(const AgentParams& params,
                                          FieldUse use = FieldUse::Query);

/// The FieldUse::None level summary for a unit query q: K rows of q, sigma 0, sizes 1.
ClusterSummary queryOnlySummary(const Eigen::VectorXf& q, int k);

}  // namespace proreff
