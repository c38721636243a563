#pragma once
// The human participant as an Agent: decide() returns the move the UI queued, so a human episode
// runs in the same EpisodeRunner as the agents (same goals, tau_stop, steps and SPL).
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/search/agent.h"
#include "core/search/human_session.h"
#include "core/search/simulator.h"

namespace proreff {

class HumanAgent : public Agent {
  public:
    std::string name() const override { return "human"; }
    void reset(const EpisodeContext& context) override;
    void observe(int node) override;
    /// The queued move (mode "human"). Throws std::logic_error when nothing is queued.
    Decision decide(int current) override;

    /// Queues a move to graph node `node` (any node: the simulator follows the shortest path).
    void queueMove(int node);

  private:
    std::optional<Decision> queued_;
};

/// One challenge played by a human. The scored episode is an EpisodeRunner around a HumanAgent:
/// it ends at the first goal arrival (or similarity stop), as for the agents. The participant
/// goes on until declaring ("I found it" or give up); those later moves are kept in the
/// HumanRecord, not scored. Neither a declaration nor a look is a step.
class HumanTrial {
  public:
    /// Throws as EpisodeRunner does.
    HumanTrial(const SearchWorld& world, const Challenge& challenge,
               const EpisodeOptions& options = {}, const std::string& participant = "");

    /// The challenge is over: declared, or maxSteps moves made.
    bool done() const;
    /// The scored episode has ended (the participant may still be walking).
    bool scored() const { return runner_->done(); }
    /// Where the participant stands (graph node).
    int current() const { return trail_.back(); }
    /// Moves so far, scored or not.
    int steps() const { return int(trail_.size()) - 1; }
    /// The viewpoint before the current one on the participant's trail; -1 at the start.
    int previous() const;
    /// One move to graph node `node`, `seconds` after the challenge began. No-op when done().
    void moveTo(int node, double seconds = 0);
    /// A look; recorded only.
    void look(double yaw, double pitch, double seconds = 0);
    /// "I found it" while looking at (yaw, pitch). Ends the challenge; when the scored episode
    /// had not ended, it ends unsuccessfully with stop reason "declared". No-op when done().
    void declareFound(double yaw, double pitch, double seconds = 0);
    /// Ends the challenge; an episode not yet scored ends unsuccessfully ("gave_up"). No-op
    /// when done().
    void giveUp(double seconds = 0);
    /// One session action of this challenge ("move", "look", "found", "give_up"; others are
    /// ignored). std::invalid_argument for a move to an unknown viewpoint or after done().
    void apply(const HumanAction& action, double seconds);
    /// The scored episode with its HumanRecord (agent "human").
    Episode episode() const;

  private:
    void end(const std::string& declared, double seconds);

    const SearchWorld& world_;
    HumanAgent agent_;
    std::unique_ptr<EpisodeRunner> runner_;
    int maxSteps_;
    std::vector<int> trail_;
    HumanRecord record_;
    bool ended_ = false;
    std::string unscoredReason_;  ///< "gave_up" / "declared" when that ended an unscored episode
};

}  // namespace proreff
