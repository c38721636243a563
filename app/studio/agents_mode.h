#pragma once
// The agents mode: 2-4 agents side by side on one challenge, one viewport each over the shared
// camera. Live (--challenges): each agent runs through an EpisodeRunner, one decision per Step.
// Replay (--runs): the episodes of a `proreff search` run folder; no agent runs. Either way a
// timeline step selects the prefix of each episode log drawn (observed cloud, path, decisions).
// Colouring: the similarity to the target, or (the "cells" colouring) each ProReFF agent's cell
// scores of its latest scored decision at the selected level (agents_cells.cpp).
// From the UI (Step, Run, Play) live decisions run on a worker thread, so the window keeps
// drawing while an agent thinks; scripts wait for them.
#include <functional>
#include <future>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "app/studio/coloring.h"
#include "app/studio/point_quantity.h"
#include "app/studio/studio_mode.h"
#include "core/search/agent.h"
#include "core/search/challenge.h"
#include "core/search/episode.h"
#include "core/search/search_world.h"
#include "core/search/simulator.h"
#include "renderer/line_renderer.h"

namespace proreff::app {

class ActionRegistry;

struct AgentTrack {
    std::string name;
    std::unique_ptr<Agent> agent;           ///< live only
    std::unique_ptr<EpisodeRunner> runner;  ///< live only
    Episode replay;                         ///< replay only
    /// Live: the runner's log and end as of the last decisions taken in, copied on the UI
    /// thread when no decision is in flight, so drawing never reads what the worker writes.
    Episode shown;
    bool shownDone = false;
    std::unique_ptr<LineRenderer> path;
    int uploadedStep = -1;          ///< the timeline step of the mask and path
    size_t uploadedVisibility = 0;  ///< the studio's floor mask version they were made with
    std::vector<uint8_t> mask;      ///< the points observed up to the step (and shown)
    uint64_t maskKey = 0;           ///< changes with the mask
    PointQuantity similarity{"similarity to the target", RangeFit::Manual, {0.f, 0.7f}};
    PointQuantity cells{"cell D"};  ///< of cellsShown (reversed: the lowest D bright)
    std::string cellsShown;         ///< "STEP LEVEL" of the cell scores in `cells`
    size_t observedPoints = 0;

    const Episode& episode() const { return runner ? shown : replay; }
    bool done() const { return !runner || shownDone; }
};

class AgentsMode : public StudioMode {
  public:
    ~AgentsMode() override;  ///< waits for decisions in flight
    const char* name() const override { return "agents"; }
    void drawPanels(Studio& s) override;
    /// The controls on the left, the colour bar on the right once opened, each agent's panel in
    /// the strip under its view.
    DockNeeds dock(const Studio& s) const override;
    int viewportCount(const Studio& s) const override;
    std::string viewportTitle(const Studio& s, int i) const override;
    void drawViewport(Studio& s, int i, const Viewport& vp) override;
    /// "similarity" (to the target, each agent's observed cloud) and "cells" (a ProReFF agent's
    /// logged cell scores; the similarity for the others).
    std::vector<Coloring*> colorings() const override;
    std::string busyWith() const override;
    /// Waits for the challenge being opened and the decisions in flight.
    void settle(Studio& s) override;
    AgentsMode();

    /// Reads the options' challenges or runs and opens the first (or --challenge) challenge.
    /// Throws UsageError / DataError on bad input.
    void open(Studio& s);
    /// Opens challenge `id`; in another building, once its scan has loaded off the UI thread
    /// (Studio::selectScan; scripts settle). Throws UsageError listing the known ids.
    void selectChallenge(Studio& s, const std::string& id);
    /// Live: 2-4 agent names; replay: the run's agents to show. Live agents that need another
    /// encoder's cloud load it off the UI thread (busyWith says so; settle waits), then show.
    /// Throws UsageError.
    void setAgents(Studio& s, const std::vector<std::string>& names);
    /// Live: n decisions of every agent not done; the timeline follows the latest step.
    /// Replay: moves the timeline n steps on. wait = false (the UI): the decisions run on a
    /// worker thread and are taken in by poll(); ignored (with a notice) while others are in
    /// flight. A worker's error is rethrown by poll() / wait().
    void step(Studio& s, int n = 1, bool wait = true);
    /// Live: runs every agent to its end; replay: timeline to the end. wait as for step().
    void runAll(Studio& s, bool wait = true);
    /// True while live decisions run on the worker thread.
    bool busy() const { return work_.valid(); }
    /// Takes in finished worker decisions (the view follows); nothing when none finished.
    void poll(Studio& s);
    /// Blocks until the decisions in flight are done, then poll().
    void wait(Studio& s);
    /// Shows the first `step` decisions (clamped to [0, maxStep()]).
    void setTimeline(Studio& s, int step);
    /// Live: restarts the episodes; replay: timeline to 0.
    void reset(Studio& s);
    /// Live: the run seed of the episodes (as `search --seed`), then restarts them. Default: the
    /// studio's --seed, or the replayed run's seed after live(). Throws UsageError in replay.
    void setSeed(Studio& s, uint64_t seed);
    uint64_t seed() const { return seed_; }
    /// Replay -> live: the shown agents run live on the current challenge with the run's seed
    /// and ProReFF's tau of the shown episodes, so their decisions are the replayed ones. Throws
    /// UsageError when fewer than 2 distinct agents are shown (or the agents cannot be made,
    /// e.g. ProReFF without --model).
    void live(Studio& s);
    /// Replay: every agent (and tau) the run holds for the current challenge, in file order.
    std::vector<std::string> runAgents() const;

    bool opened() const { return world_ != nullptr; }
    bool replaying() const { return replay_; }
    int timeline() const { return timeline_; }
    /// The most decisions any shown agent has logged.
    int maxStep() const;
    const std::vector<AgentTrack>& tracks() const { return tracks_; }
    const std::vector<Challenge>& challenges() const { return challenges_; }
    const Challenge* challenge() const;
    /// "step 1 of 3: qf-dino path 2 visited 2 points 340, proreff ..." (stdout and status bar).
    std::string summary() const;

    /// The most agents side by side.
    static constexpr size_t kMaxAgentsShown = 4;
    /// One line of the views' legend: a mark's colour, whether it is a disc (else a line) and
    /// what it means.
    struct LegendEntry {
        Eigen::Vector3f color;
        bool disc = false;
        std::string text;
    };
    /// The marks the agent views draw: each agent's path colour, the start, the goals.
    std::vector<LegendEntry> legend() const;
    /// The docked layout's sizes: the controls' column, the colour bar's column, the strip of
    /// agent panels under the views.
    static constexpr float kPanelColumn = 316.f, kBarColumn = 150.f, kAgentStrip = 210.f;
    /// Track i's quantity in the shown colouring (its cell D when colouring by cells and it has
    /// scored a decision up to the timeline, else its similarity); null past the tracks.
    PointQuantity* trackQuantity(Studio& s, size_t i);

    bool playing = false;
    float speed = 2.f;  ///< steps per second while playing. Default 2.

  private:
    void requireOpened() const;
    /// Runs `work` (live decisions) on the worker thread, or here when wait.
    void launch(Studio& s, std::function<void()> work, bool wait);
    /// Copies every live runner's log into its track (UI thread, no decision in flight).
    void takeIn();
    /// The encoders of the world challenge c needs (the shown cloud's, the agents') and its key.
    /// UsageError when c is not in the shown building or it has no cloud.
    std::pair<std::vector<std::string>, std::string> worldKey(const Studio& s,
                                                              const Challenge& c) const;
    /// Builds the world of challenge i off the UI thread (or, when it is built, opens it now).
    void startWorld(Studio& s, size_t challenge);
    /// Takes in a built world (with `wait`, waits for it) and opens its challenge.
    void finishWorld(Studio& s, bool wait);
    void finishOpening(Studio& s, size_t challenge);
    /// Builds the world of c here when it is not the one built; the target's similarity.
    void openWorld(Studio& s, const Challenge& c);
    /// openWorld() and makeTracks() for the current challenge (agents, seed or replay changed).
    void reopen(Studio& s);
    void makeTracks(Studio& s);
    /// Keeps the first track's colour styles for the next tracks.
    void rememberStyles();
    /// Track i's mask (observed and shown) and path for the timeline.
    void upload(Studio& s, size_t i);
    /// The decision whose cell scores colour track i in the cells colouring: the latest scored
    /// one up to the timeline (null when not colouring by cells or the agent logs none).
    const StepRecord* cellDecision(const Studio& s, size_t i) const;
    /// Track i's cell D at the level from decision d, recomputed when d or the level changed.
    void fillCells(Studio& s, AgentTrack& t, const StepRecord& d);
    void drawAgentPanel(Studio& s, size_t i, const Rect& slot);
    void drawControls(Studio& s, const Rect& slot);
    /// The agents' checkboxes (known agents live, the run's in a replay), "Show these", the
    /// live seed and "Run these live".
    void drawAgentPicker(Studio& s);

    bool replay_ = false;
    uint64_t seed_ = 0;  ///< live episodes' run seed
    double tau_ = 0.3;   ///< live ProReFF's exploit threshold
    std::vector<Challenge> challenges_;
    std::vector<Episode> runEpisodes_;  ///< replay: every episode of the run folder
    std::vector<std::string> agentNames_;
    size_t challenge_ = 0;
    std::unique_ptr<SearchWorld> world_;
    std::string worldScan_;
    std::string encoder_;  ///< the drawn cloud's encoder
    std::vector<AgentTrack> tracks_;
    std::vector<float> similarity_;  ///< of the drawn cloud to the target
    int timeline_ = 0;
    float playClock_ = 0.f;
    uint64_t masks_ = 0;   ///< the last mask key handed out
    std::string opening_;  ///< the challenge whose building or world loads ("" when none)
    struct WorldJob {
        std::future<std::unique_ptr<SearchWorld>> result;
        size_t challenge = 0;
        std::string key;
    };
    std::optional<WorldJob> worldJob_;
    std::unique_ptr<Coloring> similarityColoring_, cellsColoring_;
    /// The colour map and range the next tracks' quantities start with.
    PointQuantity similarityStyle_{"similarity", RangeFit::Manual, {0.f, 0.7f}};
    PointQuantity cellsStyle_{"cell D"};
    std::future<void> work_;  ///< the decisions in flight (invalid when none)
    /// The picker's ticked agents, by name (never by position: the list's order differs between
    /// replay and live), filled from the shown tracks whenever pickedFor_ changes.
    std::set<std::string> picked_;
    std::string
        pickedFor_;  ///< challenge, replay or live, and the shown agents they were filled for
};

/// Adds `challenge`, `agents`, `step`, `wait`, `run`, `timeline`, `play`, `reset-agents` to the
/// registry.
void addAgentsActions(ActionRegistry& r);

}  // namespace proreff::app
