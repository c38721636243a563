#pragma once
// Per-participant figures of human episodes: what the paper's rule scored beside what the
// participant declared ("I found it"), and the wall-clock time. `proreff report` prints them
// under the tables; the studio shows a participant's own at the end of the session.
#include <string>
#include <vector>

#include "core/search/episode.h"

namespace proreff {

struct ParticipantSummary {
    std::string participant;  ///< "" for episodes without a HumanRecord
    int challenges = 0;
    int reached = 0;             ///< successes by the paper's rule (a goal reached)
    int declaredFound = 0;       ///< "I found it"
    int declaredAndReached = 0;  ///< "I found it" in a challenge the rule scores a success
    int gaveUp = 0;
    double spl = 0;          ///< mean SPL
    double meanSeconds = 0;  ///< per challenge
    double meanMoves = 0;    ///< every move, also those after the scored path ended
};

/// One row per participant (in order of first appearance) over the episodes of agent "human";
/// other agents' episodes are ignored.
std::vector<ParticipantSummary> summariseParticipants(const std::vector<Episode>& episodes);

/// A Markdown table of the rows ("" when there are none).
std::string formatParticipantsMarkdown(const std::vector<ParticipantSummary>& rows);

}  // namespace proreff
