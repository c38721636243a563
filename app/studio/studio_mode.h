#pragma once
// A studio mode: its panels and its viewports over the shared camera. Explore (scene + heatmaps)
// is the first; the agents side-by-side view, run replay and the human mode join as further
// modes (each adds its panels, its viewports and, through the action registry, its actions).
#include <string>

#include "app/studio/scene_view.h"

namespace proreff::app {

class Studio;

class StudioMode {
  public:
    virtual ~StudioMode() = default;
    /// Shown in the mode selector and accepted by the `mode` action.
    virtual const char* name() const = 0;
    /// The mode's ImGui panels (called between ImGui::NewFrame and ImGui::Render).
    virtual void drawPanels(Studio& studio) = 0;
    /// Pixels on the left kept for the mode's panels (the views start after them). Default 0.
    virtual int panelColumn(const Studio& studio) const { return 0; }
    /// How many viewports side by side. Default 1.
    virtual int viewportCount(const Studio& studio) const { return 1; }
    /// Title drawn over viewport i (empty: none).
    virtual std::string viewportTitle(const Studio& studio, int i) const { return ""; }
    /// Draws viewport i (the framebuffer is bound and cleared).
    virtual void drawViewport(Studio& studio, int i, const Viewport& vp) = 0;
    /// Blocks until the mode's background work (loading, computing) has finished and its result
    /// is shown; scripts call it before frames and screenshots. Default: nothing to wait for.
    virtual void settle(Studio& studio) {}
    /// True when the cells colouring scores the whole cloud's map for the text query (explore);
    /// false when the mode colours cells from its own data (the agents' logs).
    virtual bool scoresCellMap() const { return false; }
    /// True when the mode reads the keyboard itself (the studio's shortcuts are then off).
    virtual bool ownsKeyboard() const { return false; }
};

}  // namespace proreff::app
