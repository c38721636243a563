#include "core/search/human_export.h"

#include <map>
#include <memory>

#include "core/errors.h"
#include "core/search/human_agent.h"
#include "core/search/search_world.h"

namespace proreff {

std::vector<Episode> exportEpisodes(const std::vector<HumanAction>& actions,
                                    const ChallengeSet& challenges, const WorldLoader& world,
                                    const std::string& nameForErrors, EpisodeOptions options) {
    std::map<std::string, const Challenge*> byId;
    for (const Challenge& c : challenges.challenges) byId[c.id] = &c;
    std::vector<Episode> out;
    std::unique_ptr<HumanTrial> trial;
    std::string participant;
    for (size_t k = 0; k < actions.size(); ++k) {
        const HumanAction& a = actions[k];
        const std::string where = "action " + std::to_string(k + 1) + " (" + a.type + "): ";
        auto fail = [&](const std::string& why) { throw DataError(nameForErrors, where + why); };
        try {
            (void)isoSeconds(a.time);  // every time stamp is checked, the seconds use them later
        } catch (const std::invalid_argument& e) {
            fail(e.what());
        }
        if (a.type == "start") {
            options.seed = a.seed;
            participant = a.participant;
        } else if (a.type == "challenge") {
            const auto it = byId.find(a.challenge);
            if (it == byId.end()) fail("challenge '" + a.challenge + "' is not in the challenges");
            if (it->second->start != a.start)
                fail("start '" + a.start + "' is not the challenge's ('" + it->second->start +
                     "')");
            trial = std::make_unique<HumanTrial>(world(it->second->scan), *it->second, options,
                                                 participant);
        } else if (a.type == "resume") {
            continue;  // its dead time is left out by challengeSeconds
        } else if (!trial) {
            fail("outside a challenge");
        } else if (a.type != "done") {
            try {
                trial->apply(a, challengeSeconds(actions, k));
            } catch (const std::invalid_argument& e) {
                fail(e.what());
            }
        } else {
            const Episode e = trial->episode();
            if (!trial->done())
                fail("the challenge has not ended (no \"found\", give-up or step limit)");
            if (e.success != a.success)
                fail(std::string("recorded success ") + (a.success ? "true" : "false") +
                     ", the simulator says " + (e.success ? "true" : "false"));
            out.push_back(e);
            trial.reset();
        }
    }
    return out;
}

std::vector<Episode> exportEpisodes(const std::filesystem::path& session,
                                    const ChallengeSet& challenges, const WorldLoader& world,
                                    EpisodeOptions options) {
    const HumanSessionFile f = readHumanSession(session);
    return exportEpisodes(f.actions, challenges, world, session.string(), options);
}

}  // namespace proreff
