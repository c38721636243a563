#pragma once
// A studio mode: its panels, its viewports over the shared camera, its colourings and its state.
// Explore (scene + heatmaps) is the first; the agents side by side (live or a run's replay) and
// the human study are the others. Each mode's script actions are declared with it
// (addAgentsActions, addHumanActions) and enter the mode before they run.
#include <string>
#include <vector>

#include "app/studio/scene_view.h"
#include "app/studio/studio_layout.h"

namespace proreff::app {

class Coloring;
class Studio;

class StudioMode {
  public:
    virtual ~StudioMode() = default;
    /// Shown in the mode selector and accepted by the `mode` action.
    virtual const char* name() const = 0;
    /// The mode's ImGui panels (called between ImGui::NewFrame and ImGui::Render).
    virtual void drawPanels(Studio& studio) = 0;
    /// The panel columns and strip docked around the views (studio_layout.h). Default none.
    virtual DockNeeds dock(const Studio& studio) const { return {}; }
    /// How many viewports side by side. Default 1.
    virtual int viewportCount(const Studio& studio) const { return 1; }
    /// Title drawn over viewport i (empty: none).
    virtual std::string viewportTitle(const Studio& studio, int i) const { return ""; }
    /// Draws viewport i (the framebuffer is bound and cleared).
    virtual void drawViewport(Studio& studio, int i, const Viewport& vp) = 0;
    /// Blocks until the mode's background work (loading, computing) has finished and its result
    /// is shown; scripts call it before frames and screenshots. Default: nothing to wait for.
    virtual void settle(Studio& studio) {}
    /// What the mode runs in the background ("" when nothing); the status bar shows it.
    virtual std::string busyWith() const { return ""; }
    /// The "colour by" list, in order (empty: the mode colours nothing). The colourings belong
    /// to the mode.
    virtual std::vector<Coloring*> colorings() const { return {}; }
    /// Called when the studio switches to this mode and away from it. Default: nothing.
    virtual void enter(Studio& studio) {}
    virtual void leave(Studio& studio) {}
    /// False when its views draw no scene (the human mode's panorama is in its window and
    /// recorded with Studio::addViewBox). Default true.
    virtual bool drawsScene() const { return true; }
    /// True when the mode reads the keyboard itself (the studio's shortcuts are then off).
    virtual bool ownsKeyboard() const { return false; }
};

}  // namespace proreff::app
