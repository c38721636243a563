#pragma once
// The human-baseline mode (`proreff view --human`): an ID entry, an instruction screen with an
// unscored practice challenge, then per challenge only what an agent sees: the current
// viewpoint as a 360-degree panorama (dragged to look around, wheel to zoom), the target's
// name, the neighbouring viewpoints as markers in the image at their true direction (click to
// walk there), "back", "I found it" (click on the object first), give up (confirmed), and at the
// end a summary of the participant's challenges. No map. Every action is written to the session
// (core/search/human_study.h) before the view moves on; the study's work (moves, loading a
// building, stitching a panorama) runs off the UI thread, and clicks while it runs are dropped.
#include <memory>
#include <string>

#include "app/studio/studio_mode.h"
#include "app/studio/studio_options.h"

namespace proreff::app {

class ActionRegistry;
struct HumanState;

class HumanMode : public StudioMode {
  public:
    /// Reads the challenge file (DataError naming it) and checks it against the world. With
    /// options.participant, a new session shows the instructions; an existing one resumes.
    explicit HumanMode(const StudioOptions& options);
    ~HumanMode() override;

    const char* name() const override { return "human"; }
    void drawPanels(Studio& studio) override;
    void drawViewport(Studio& studio, int i, const Viewport& vp) override;
    void settle(Studio& studio) override;
    bool ownsKeyboard() const override { return true; }  ///< a participant's keys only
    bool drawsScene() const override { return false; }   ///< the panorama, in its window

    // The actions (buttons and script lines). UsageError when not possible now.
    /// Enters the participant ID: resumes an existing session, else shows the instructions.
    void setParticipant(Studio& studio, const std::string& id);
    /// Starts the practice challenge (from the instructions; not scored, not written).
    void practice(Studio& studio);
    /// Opens the session and its first challenge (no-op when it is open already).
    void beginStudy(Studio& studio);
    void moveTo(Studio& studio, const std::string& viewpoint);
    void moveNeighbour(Studio& studio, int k);
    void back(Studio& studio);
    /// Turns the view to (yaw, pitch) degrees (world azimuth, elevation) and logs the look.
    void look(Studio& studio, double yaw, double pitch);
    /// "I found it" pointing at (yaw, pitch) degrees.
    void found(Studio& studio, double yaw, double pitch);
    void giveUp(Studio& studio);

    /// What the mode shows and where the participant stands (read by the in-process tests).
    const HumanState& state() const;

  private:
    std::unique_ptr<HumanState> s_;
};

/// Adds participant, practice, begin-study, move-to, move-neighbour, back, give-up, look and found
/// to the registry (each enters the human mode; UsageError without --human).
void addHumanActions(ActionRegistry& r);

}  // namespace proreff::app
