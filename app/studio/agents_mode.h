#pragma once
// The agents mode: the views of an AgentsSession (agents_session.h), 2-4 agents side by side on
// one challenge, one viewport each over the shared camera. The session holds the challenges or
// the replayed run, the world, the live agents and the timeline; the mode draws it: per agent
// the points observed up to the timeline step, the path, the panels, and the colourings (the
// similarity to the target, or, the "cells" colouring, each ProReFF agent's cell scores of its
// latest scored decision at the selected level, agents_cells.cpp). From the UI (Step, Run, Play)
// live decisions run on the session's worker thread, so the window keeps drawing while an agent
// thinks; scripts wait for them.
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "app/studio/agents_session.h"
#include "app/studio/coloring.h"
#include "app/studio/point_quantity.h"
#include "app/studio/studio_mode.h"
#include "core/search/episode.h"
#include "renderer/line_renderer.h"

namespace proreff::app {

class ActionRegistry;

/// What the mode draws of one run of the session: its GL path, its mask and its quantities.
struct AgentView {
    std::unique_ptr<LineRenderer> path;
    int uploadedStep = -1;          ///< the timeline step of the mask and path
    size_t uploadedVisibility = 0;  ///< the studio's floor mask version they were made with
    std::vector<uint8_t> mask;      ///< the points observed up to the step (and shown)
    uint64_t maskKey = 0;           ///< changes with the mask
    PointQuantity similarity{"similarity to the target", RangeFit::Manual, {0.f, 0.7f}};
    PointQuantity cells{"cell D"};  ///< of cellsShown (reversed: the lowest D bright)
    std::string cellsShown;         ///< "STEP LEVEL" of the cell scores in `cells`
};

class AgentsMode : public StudioMode {
  public:
    AgentsMode();
    ~AgentsMode() override;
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

    /// The session the mode draws (its state; the actions below go through it).
    AgentsSession& session() { return session_; }
    const AgentsSession& session() const { return session_; }

    /// Reads the options' challenges or runs and opens the first (or --challenge) challenge.
    /// Throws UsageError / DataError on bad input.
    void open(Studio& s);
    /// Opens challenge `id`; in another building, once its scan has loaded off the UI thread
    /// (Studio::selectScan; scripts settle). Throws UsageError listing the known ids.
    void selectChallenge(Studio& s, const std::string& id);
    // As the session's (agents_session.h); the views follow.
    void setAgents(Studio& s, const std::vector<std::string>& names);
    void step(Studio& s, int n = 1, bool wait = true);
    void runAll(Studio& s, bool wait = true);
    bool busy() const { return session_.busy(); }
    /// Takes in a built world and finished worker decisions (a building that failed to load ends
    /// its challenge's opening).
    void poll(Studio& s);
    void wait(Studio& s);
    void setTimeline(Studio& s, int step);
    void reset(Studio& s);
    void setSeed(Studio& s, uint64_t seed);
    uint64_t seed() const { return session_.seed(); }
    void live(Studio& s);
    std::vector<std::string> runAgents() const { return session_.runAgents(); }

    bool opened() const { return session_.opened(); }
    bool replaying() const { return session_.replaying(); }
    int timeline() const { return session_.timeline(); }
    int maxStep() const { return session_.maxStep(); }
    const std::vector<AgentRun>& tracks() const { return session_.runs(); }
    const std::vector<Challenge>& challenges() const { return session_.challenges(); }
    const Challenge* challenge() const { return session_.challenge(); }
    std::string summary() const { return session_.summary(); }

    /// The most agents side by side.
    static constexpr size_t kMaxAgentsShown = AgentsSession::kMaxAgents;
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
    /// Connects the session to the studio (its data, model, shown cloud and notices).
    void connect(Studio& s);
    /// Ends the session's opening when no world builds and the studio loads no building (the
    /// challenge's building failed to load).
    void endFailedOpening(const Studio& s);
    /// One view per run of the session, made again (keeping the first one's colour styles)
    /// whenever the session made its runs again.
    void syncViews();
    /// View i's mask (observed and shown) and path for the timeline.
    void upload(Studio& s, size_t i);
    /// The decision whose cell scores colour track i in the cells colouring: the latest scored
    /// one up to the timeline (null when not colouring by cells or the agent logs none).
    const StepRecord* cellDecision(const Studio& s, size_t i) const;
    /// View v's cell D at the level from decision d, recomputed when d or the level changed.
    void fillCells(Studio& s, AgentView& v, const StepRecord& d);
    void drawAgentPanel(Studio& s, size_t i, const Rect& slot);
    void drawControls(Studio& s, const Rect& slot);
    /// The agents' checkboxes (known agents live, the run's in a replay), "Show these", the
    /// live seed and "Run these live".
    void drawAgentPicker(Studio& s);

    AgentsSession session_;
    std::vector<AgentView> views_;
    uint64_t viewsFor_ = 0;  ///< the session's runsVersion() of views_
    float playClock_ = 0.f;
    uint64_t masks_ = 0;  ///< the last mask key handed out
    std::unique_ptr<Coloring> similarityColoring_, cellsColoring_;
    /// The colour map and range the next views' quantities start with.
    PointQuantity similarityStyle_{"similarity", RangeFit::Manual, {0.f, 0.7f}};
    PointQuantity cellsStyle_{"cell D"};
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
