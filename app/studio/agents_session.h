#pragma once
// The agents mode's session, apart from its views: no GL, no ImGui, no Studio. It holds the
// challenges of a challenge file (live agents) or the episodes of a `proreff search` run folder
// (replay), the SearchWorld of the open challenge (built off the UI thread), one run per shown
// agent (live: made as `search` makes it, core/search/search_episode.h; replay: its logged
// episode), the worker thread live decisions run on, and the timeline over the runs' logs.
// AgentsMode (agents_mode.h) draws it; tests/studio/agents_session_test.cpp drives it alone.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <future>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/search/challenge.h"
#include "core/search/episode.h"
#include "core/search/search_episode.h"
#include "core/search/search_world.h"

namespace proreff::app {

/// What to open: a challenge file (live agents) or a run folder (replay), not both.
struct AgentsSource {
    std::filesystem::path challenges;
    std::filesystem::path runs;
    /// Live: 2-4 agents (default: qf-dino and proreff with a model, else qf-dino and bfs).
    /// Replay: the run's agents to show (default: replayOpeningAgents, episode_replay.h).
    std::vector<std::string> agents;
    uint64_t seed = 0;  ///< live episodes' run seed
};

/// What the session builds on, read from its host whenever it builds a world or makes runs.
struct AgentsInputs {
    std::filesystem::path data;   ///< the data folder ("" : none open)
    std::filesystem::path model;  ///< ProReFF's field ("" : none)
    std::string scan;             ///< the building the views show ("" while none)
    std::string encoder;          ///< the drawn cloud's encoder role ("" : the scan has none)
};

/// One shown agent: live, its episode and the copy of its log the UI reads; replay, the log.
struct AgentRun {
    std::string name;                     ///< the agent's name; a replay's second tau adds " tau=T"
    std::unique_ptr<SearchEpisode> live;  ///< live only (the worker steps it)
    Episode replay;                       ///< replay only
    /// Live: the episode and its end as of the last decisions taken in, copied on the UI thread
    /// when no decision is in flight, so readers never see what the worker writes.
    Episode shown;
    bool shownDone = false;

    const Episode& episode() const { return live ? shown : replay; }
    bool done() const { return !live || shownDone; }
};

class AgentsSession {
  public:
    using Inputs = std::function<AgentsInputs()>;
    using Notify = std::function<void(const std::string&)>;
    /// The most agents side by side.
    static constexpr size_t kMaxAgents = 4;

    /// `inputs` is asked for the data, model and shown cloud (UI thread); `notify` gets the lines
    /// a user should see ("agents: challenge ...", the summary). Either may be set later.
    explicit AgentsSession(Inputs inputs = {}, Notify notify = {});
    ~AgentsSession();  ///< waits for the decisions and the world in flight
    AgentsSession(const AgentsSession&) = delete;
    AgentsSession& operator=(const AgentsSession&) = delete;
    void connect(Inputs inputs, Notify notify);

    /// Reads the source's challenges (checked against the data) or run; opens no challenge
    /// (openChallenge). A bad source leaves the session as it was. Returns what a run's reading
    /// skipped (RunReplay::notes). Throws UsageError (no data, both or neither of challenges and
    /// runs, a live agent count out of 2-4) and DataError (a bad file).
    std::vector<std::string> open(const AgentsSource& source);
    /// The index of challenge `id`. Throws UsageError listing the known ids (or, before open(),
    /// saying how to open the mode).
    size_t findChallenge(const std::string& id) const;
    /// Challenge i waits for its building, which the host loads: the runs (of the building shown
    /// until then) go, and busyWith() says "opening challenge ID" until openChallenge(i) or
    /// cancelOpening().
    void beginOpening(size_t challenge);
    /// Opens challenge i in the shown building: its world builds off the calling thread (poll()
    /// or wait() take it in and make the runs), or, when the built world fits, the runs are made
    /// now. Throws UsageError when the challenge is not in the shown building or it has no cloud.
    void openChallenge(size_t challenge);
    /// findChallenge() and openChallenge(): for a challenge in the shown building.
    void selectChallenge(const std::string& id);
    /// Drops the opening of beginOpening() (its building failed to load); nothing when a world
    /// builds.
    void cancelOpening();

    /// Live: 2-4 agent names; replay: 1-4 of the run's agents to show. Live agents that need
    /// another encoder's cloud build their world off the calling thread (busyWith says so;
    /// wait() takes it in), the shown runs stay until then. Throws UsageError (the session as
    /// it was).
    void setAgents(const std::vector<std::string>& names);
    /// Live: n decisions of every agent not done; the timeline follows the latest step. Replay:
    /// moves the timeline n steps on. wait = false: the decisions run on the worker thread,
    /// taken in by poll(); ignored (with a notice) while others are in flight. A worker's error
    /// is rethrown by poll() / wait().
    void step(int n = 1, bool wait = true);
    /// Live: runs every agent to its end; replay: timeline to the end. wait as for step().
    void runAll(bool wait = true);
    /// Takes in a built world and finished worker decisions; nothing when none finished.
    void poll();
    /// Blocks until the world and the decisions in flight are done, then poll().
    void wait();
    /// Shows the first `step` decisions (clamped to [0, maxStep()]).
    void setTimeline(int step);
    /// Live: restarts the episodes; replay: timeline to 0.
    void reset();
    /// Live: the run seed of the episodes (as `search --seed`), then restarts them. Throws
    /// UsageError in a replay.
    void setSeed(uint64_t seed);
    /// Replay -> live: the shown agents run live on the current challenge with the run's seed
    /// and ProReFF's tau of the shown episodes, so their decisions are the replayed ones (the
    /// world is rebuilt here when the agents need more clouds). Throws UsageError when fewer
    /// than 2 distinct agents are shown or they cannot be made (ProReFF without a model); the
    /// replay stays then. Nothing when live.
    void live();
    /// Replay: every agent the run holds for the current challenge, in file order.
    std::vector<std::string> runAgents() const;

    /// UsageError unless a challenge is open (and none is opening).
    void requireOpened() const;
    bool opened() const { return world_ != nullptr; }
    bool replaying() const { return replay_; }
    bool busy() const { return work_.valid(); }  ///< live decisions on the worker thread
    /// True from beginOpening() / openChallenge() / setAgents() until the runs are made.
    bool opening() const { return !opening_.empty(); }
    bool worldBuilding() const { return worldJob_.has_value(); }
    /// "opening challenge ID", "agents deciding" or "".
    std::string busyWith() const;
    uint64_t seed() const { return seed_; }
    int timeline() const { return timeline_; }
    /// The most decisions any run has logged.
    int maxStep() const;
    const std::vector<AgentRun>& runs() const { return runs_; }
    /// Bumped whenever the runs are made again (another challenge, agents, seed, reset, live).
    uint64_t runsVersion() const { return runsVersion_; }
    const std::vector<Challenge>& challenges() const { return challenges_; }
    /// The open challenge; null before one was opened.
    const Challenge* challenge() const;
    size_t challengeIndex() const { return challenge_; }
    /// The open challenge's world; null before.
    const SearchWorld* world() const { return world_.get(); }
    /// The drawn cloud's encoder the world was opened with, and its similarity to the target.
    const std::string& encoder() const { return encoder_; }
    const std::vector<float>& similarity() const { return similarity_; }
    /// Where a run's viewpoint ids come from, for errors: the run folder, or the live agent.
    std::string sourceOf(size_t run) const;
    /// "step 1 of 3: qf-dino path 2 visited 2 points 340; proreff ..." (with "(success, goal)"
    /// for an agent done at the step).
    std::string summary() const;

  private:
    AgentsInputs inputs() const;
    void say(const std::string& message) const;
    /// The encoders of the world challenge c needs (the shown cloud's, the agents') and its key.
    /// UsageError when c is not in the shown building or it has no cloud.
    std::pair<std::vector<std::string>, std::string> worldKey(const AgentsInputs& in,
                                                              const Challenge& c) const;
    void startWorld(size_t challenge);
    void finishWorld(bool wait);
    void finishOpening(size_t challenge);
    /// The world of the current challenge (built here when it is not the one built), then the
    /// runs.
    void reopen();
    void makeRuns();
    void clearRuns();
    void launch(std::function<void()> work, bool wait);
    /// Copies every live episode into its run's `shown` (no decision in flight).
    void takeIn();

    Inputs inputs_;
    Notify notify_;
    bool replay_ = false;
    std::filesystem::path runFolder_;
    uint64_t seed_ = 0;
    double tau_ = 0.3;  ///< live ProReFF's exploit threshold
    std::vector<Challenge> challenges_;
    std::vector<Episode> runEpisodes_;  ///< replay: every episode of the run folder
    std::vector<std::string> agentNames_;
    size_t challenge_ = 0;
    std::unique_ptr<SearchWorld> world_;
    std::string worldKey_;
    std::string encoder_;
    std::vector<float> similarity_;
    std::vector<AgentRun> runs_;
    uint64_t runsVersion_ = 0;
    int timeline_ = 0;
    std::string opening_;  ///< the challenge whose building or world loads ("" when none)
    struct WorldJob {
        std::future<std::unique_ptr<SearchWorld>> result;
        size_t challenge = 0;
        std::string key;
    };
    std::optional<WorldJob> worldJob_;
    std::future<void> work_;  ///< the decisions in flight (invalid when none)
};

}  // namespace proreff::app
