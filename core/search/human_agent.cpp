#include "core/search/human_agent.h"

#include <stdexcept>

#include "core/search/search_world.h"

namespace proreff {

void HumanAgent::reset(const EpisodeContext&) {
    queued_.reset();
}

void HumanAgent::observe(int) {}

Decision HumanAgent::decide(int) {
    if (!queued_) throw std::logic_error("HumanAgent::decide: no move queued");
    Decision d = std::move(*queued_);
    queued_.reset();
    return d;
}

void HumanAgent::queueMove(int node) {
    Decision d;
    d.target = node;
    d.info.mode = "human";
    queued_ = std::move(d);
}

HumanTrial::HumanTrial(const SearchWorld& world, const Challenge& challenge,
                       const EpisodeOptions& options, const std::string& participant)
    : world_(world),
      runner_(std::make_unique<EpisodeRunner>(world, challenge, agent_, options)),
      maxSteps_(options.maxSteps) {
    trail_.push_back(runner_->current());
    record_.participant = participant;
}

bool HumanTrial::done() const {
    return ended_ || (runner_->done() && runner_->episode().stopReason == "max_steps") ||
           steps() >= maxSteps_;
}

int HumanTrial::previous() const {
    return trail_.size() < 2 ? -1 : trail_[trail_.size() - 2];
}

void HumanTrial::moveTo(int node, double seconds) {
    if (done()) return;
    if (!runner_->done()) {
        agent_.queueMove(node);
        runner_->step();
    }
    trail_.push_back(node);
    record_.moves = steps();
    record_.actions.push_back({"move", seconds, world_.graph().id(node), 0, 0});
    if (done()) record_.seconds = seconds;
}

void HumanTrial::look(double yaw, double pitch, double seconds) {
    if (done()) return;
    record_.actions.push_back({"look", seconds, "", yaw, pitch});
}

void HumanTrial::end(const std::string& declared, double seconds) {
    ended_ = true;
    record_.declared = declared;
    record_.declaredAt = world_.graph().id(current());
    record_.seconds = seconds;
    if (!runner_->done()) unscoredReason_ = declared == "found" ? "declared" : "gave_up";
}

void HumanTrial::declareFound(double yaw, double pitch, double seconds) {
    if (done()) return;
    record_.actions.push_back({"found", seconds, "", yaw, pitch});
    end("found", seconds);
}

void HumanTrial::giveUp(double seconds) {
    if (done()) return;
    record_.actions.push_back({"give_up", seconds, "", 0, 0});
    end("gave_up", seconds);
}

void HumanTrial::apply(const HumanAction& a, double seconds) {
    if (a.type == "move") {
        const int node = world_.graph().nodeOf(a.to);
        if (node < 0)
            throw std::invalid_argument("'" + a.to + "' is not a viewpoint of " + world_.scan());
        if (done()) throw std::invalid_argument("a move after the challenge ended");
        moveTo(node, seconds);
    } else if (a.type == "look") {
        look(a.yaw, a.pitch, seconds);
    } else if (a.type == "found") {
        declareFound(a.yaw, a.pitch, seconds);
    } else if (a.type == "give_up") {
        giveUp(seconds);
    }
}

Episode HumanTrial::episode() const {
    Episode e = runner_->episode();
    if (!unscoredReason_.empty()) {
        e.stopReason = unscoredReason_;
        e.success = false;
        e.spl = 0;
        e.splRegion = 0;
    }
    e.human = record_;
    return e;
}

}  // namespace proreff
