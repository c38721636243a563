#include "core/search/human_summary.h"

#include <fmt/core.h>

#include <map>

namespace proreff {

std::vector<ParticipantSummary> summariseParticipants(const std::vector<Episode>& episodes) {
    std::vector<ParticipantSummary> rows;
    std::map<std::string, size_t> row;
    for (const Episode& e : episodes) {
        if (e.agent != "human") continue;
        const std::string id = e.human ? e.human->participant : "";
        const auto [it, added] = row.try_emplace(id, rows.size());
        if (added) rows.emplace_back().participant = id;
        ParticipantSummary& r = rows[it->second];
        const bool found = e.human && e.human->declared == "found";
        ++r.challenges;
        r.reached += e.success;
        r.declaredFound += found;
        r.declaredAndReached += found && e.success;
        r.gaveUp += e.human && e.human->declared == "gave_up";
        r.spl += e.spl;
        r.meanSeconds += e.human ? e.human->seconds : 0;
        r.meanMoves += e.human ? e.human->moves : e.steps;
    }
    for (ParticipantSummary& r : rows) {
        r.spl /= r.challenges;
        r.meanSeconds /= r.challenges;
        r.meanMoves /= r.challenges;
    }
    return rows;
}

std::string formatParticipantsMarkdown(const std::vector<ParticipantSummary>& rows) {
    if (rows.empty()) return "";
    std::string out =
        "Human participants: the paper's rule (reached a goal) beside what each declared\n\n"
        "| participant | challenges | reached | declared found | declared and reached | gave up "
        "| SPL | seconds per challenge | moves per challenge |\n"
        "|---|---|---|---|---|---|---|---|---|\n";
    for (const ParticipantSummary& r : rows)
        out += fmt::format("| {} | {} | {} | {} | {} | {} | {:.1f} | {:.0f} | {:.1f} |\n",
                           r.participant.empty() ? "-" : r.participant, r.challenges, r.reached,
                           r.declaredFound, r.declaredAndReached, r.gaveUp, 100 * r.spl,
                           r.meanSeconds, r.meanMoves);
    return out;
}

}  // namespace proreff
