#include "core/search/human_study.h"

#include <algorithm>

#include "core/errors.h"
#include "core/search/human_assign.h"
#include "core/search/human_export.h"

namespace proreff {

bool validParticipantId(const std::string& id) {
    return !id.empty() && id.size() <= 64 && std::all_of(id.begin(), id.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_';
    });
}

HumanStudy::HumanStudy(const ChallengeSet& challenges, const HumanStudyOptions& options)
    : options_(options) {
    if (!validParticipantId(options.participant))
        throw UsageError("participant ID '" + options.participant +
                         "': use 1 to 64 letters, digits, '-' or '_'");
    challenges_ = challenges;
    for (const Challenge& c : challenges_.challenges) byId_[c.id] = &c;
    const auto file = options.sessions / (options.participant + ".jsonl");
    session_ = std::make_unique<HumanSession>(file);
    const HumanProgress& p = session_->progress();
    if (!p.started()) {
        std::vector<std::string> ids;
        for (const Challenge& c : assignChallenges(challenges.challenges, options.participant,
                                                   options.count, options.seed))
            ids.push_back(c.id);
        if (ids.empty()) throw UsageError("no challenges to assign");
        session_->start(options.participant, options.seed, ids);
    } else if (p.participant != options.participant) {
        throw UsageError(file.string() + " is the session of '" + p.participant + "'");
    } else if (!p.finished()) {
        session_->resume();
        resumed_ = true;
        const auto& a = session_->actions();
        closedSeconds_ = isoSeconds(a.back().time) - isoSeconds(a[a.size() - 2].time);
    }
    options_.episode.seed = p.seed;
    for (const std::string& id : p.challenges)
        if (!byId_.count(id))
            throw UsageError(file.string() + ": challenge '" + id +
                             "' is not in the challenge file");
    if (p.inChallenge) {
        // Replay the current challenge's actions (after its last "challenge" action).
        const auto& actions = session_->actions();
        size_t begin = actions.size();
        while (begin > 0 && actions[begin - 1].type != "challenge") --begin;
        openTrial(*byId_.at(p.challenge));
        for (size_t k = begin; k < actions.size(); ++k) {
            if (actions[k].type == "resume") continue;
            try {
                trial_->apply(actions[k], challengeSeconds(actions, k));
            } catch (const std::invalid_argument& e) {
                throw DataError(file.string(), "action " + std::to_string(k + 1) + ": " + e.what());
            }
        }
    }
    settle();
}

const SearchWorld& HumanStudy::worldOf(const std::string& scan) const {
    auto& w = worlds_[scan];
    if (!w) {
        SearchWorldOptions o;
        o.encoders = {options_.episode.stopEncoder};
        o.goals = false;
        w = std::make_unique<SearchWorld>(options_.data, scan, o);
    }
    return *w;
}

void HumanStudy::openTrial(const Challenge& challenge) {
    current_ = &challenge;
    world_ = &worldOf(challenge.scan);
    trial_ =
        std::make_unique<HumanTrial>(*world_, challenge, options_.episode, options_.participant);
}

double HumanStudy::sinceStart() const {
    return challengeSeconds(session_->actions(), session_->actions().size() - 1);
}

void HumanStudy::settle() {
    for (;;) {
        const HumanProgress& p = session_->progress();
        if (p.inChallenge) {
            if (!trial_->done()) return;
            ended_.push_back(trial_->episode());
            session_->done(ended_.back().success);
            continue;
        }
        if (p.finished()) {
            trial_.reset();
            return;
        }
        const Challenge& next = *byId_.at(p.nextChallenge());
        openTrial(next);
        session_->beginChallenge(next.id, next.start);
    }
}

std::string HumanStudy::viewpoint() const {
    return trial_ ? world_->graph().id(trial_->current()) : "";
}

std::vector<std::string> HumanStudy::neighbours() const {
    std::vector<std::string> out;
    if (!trial_) return out;
    const NavGraph& g = world_->graph();
    for (const auto& n : g.neighbours(trial_->current())) out.push_back(g.id(n.node));
    return out;
}

int HumanStudy::steps() const {
    return trial_ ? trial_->steps() : 0;
}

std::string HumanStudy::previous() const {
    if (!trial_ || trial_->previous() < 0) return "";
    return world_->graph().id(trial_->previous());
}

std::optional<std::pair<double, double>> HumanStudy::lastLook() const {
    const HumanProgress& p = session_->progress();
    if (finished() || !p.looked) return std::nullopt;
    return std::pair{p.yaw, p.pitch};
}

void HumanStudy::moveTo(const std::string& viewpoint) {
    if (finished()) throw UsageError("the session is finished");
    const int node = world_->graph().nodeOf(viewpoint);
    if (node < 0) throw UsageError("'" + viewpoint + "' is not a viewpoint of " + world_->scan());
    session_->move(this->viewpoint(), viewpoint);
    trial_->moveTo(node, sinceStart());
    settle();
}

void HumanStudy::moveNeighbour(int k) {
    if (finished()) throw UsageError("the session is finished");
    const std::vector<std::string> n = neighbours();
    if (k < 0 || k >= int(n.size()))
        throw UsageError("neighbour " + std::to_string(k) + ": the viewpoint has " +
                         std::to_string(n.size()));
    moveTo(n[size_t(k)]);
}

void HumanStudy::back() {
    const std::string to = previous();
    if (to.empty()) throw UsageError("at the challenge's start: there is no way back");
    moveTo(to);
}

void HumanStudy::look(double yaw, double pitch) {
    if (finished()) throw UsageError("the session is finished");
    session_->look(yaw, pitch);
    trial_->look(yaw, pitch, sinceStart());
}

void HumanStudy::found(double yaw, double pitch) {
    if (finished()) throw UsageError("the session is finished");
    session_->found(yaw, pitch);
    trial_->declareFound(yaw, pitch, sinceStart());
    settle();
}

void HumanStudy::giveUp() {
    if (finished()) throw UsageError("the session is finished");
    session_->giveUp();
    trial_->giveUp(sinceStart());
    settle();
}

std::vector<Episode> HumanStudy::episodes() const {
    const WorldLoader loader = [&](const std::string& scan) -> const SearchWorld& {
        return worldOf(scan);
    };
    return exportEpisodes(session_->actions(), challenges_, loader, session_->path().string(),
                          options_.episode);
}

}  // namespace proreff
