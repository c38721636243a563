#pragma once
// The ImGui panels of the studio (each draws one window; call between NewFrame and Render).
#include <functional>
#include <string>

#include "app/studio/studio_layout.h"

namespace proreff::app {

class CellsColoring;
class ExploreMode;
class Studio;

/// Begins an ImGui window docked at `slot` (placed and sized every frame, not movable or
/// resizable); end it with ImGui::End() as any window.
void beginDocked(const char* name, const Rect& slot, int extraFlags = 0);

/// Runs a UI action; a failure goes to the status bar (the ImGui frame stays balanced).
void act(Studio& studio, const std::function<void()>& action);

/// Data: scan and encoder selectors, floors, layers, viewpoints (click: fly to it).
void drawScenePanel(Studio& studio, const Rect& slot);
/// Colouring: mode, colour map, range, text query, pick, field radius.
void drawHeatmapPanel(Studio& studio, const Rect& slot);
/// Floor radio buttons (all floors, 0, 1, ...).
void drawFloorSelector(Studio& studio);
/// Level radio buttons of the cells colourings, labelled by radius ("r = 0.1 m").
void drawLevelSelector(Studio& studio);
/// The cells colouring's controls in the colour panel: field (when several) and level.
void drawCellControls(Studio& studio, CellsColoring& cells);
/// The cells colouring's window: a sortable table of the best scored cells (centre, points, D per
/// level), the lowest D at the selected level first.
void drawCellTable(Studio& studio, CellsColoring& cells, const Rect& slot);
/// Buttons that open the file dialog: a data folder, a field, a base field, a run folder.
void drawOpenButtons(Studio& studio);
/// The colour bar of the shown colouring (its first view's quantity with values, when it shows
/// scalars), captioned by the colouring, at the top of `slot`. Returns the height it took (0 when
/// nothing shows scalars).
float drawColorBar(Studio& studio, const Rect& slot);
/// The colour bar's height when shown (bar, ticks and two caption lines).
constexpr float kColorBarHeight = 330.f;
/// The shown quantity's colour map, range fit (auto, percentile, manual), range and histogram,
/// for every view of the colouring.
void drawQuantityControls(Studio& studio);
/// Bottom line: frame time, points drawn, GL renderer, last notice.
void drawStatusBar(Studio& studio);
/// The pick inspector: position, object and room, viewpoint, prediction per field, cell D per
/// level (when a point is picked).
void drawPickInspector(Studio& studio, const ExploreMode& explore, const Rect& slot);
/// "on kettle (object 12), in the kitchen (region 3)" for the pick; "" when the .house says
/// nothing of its place or there is no pick.
std::string pickPlace(const Studio& studio);
/// Object labels over the scene (when the labels layer is on).
void drawObjectLabels(Studio& studio);

}  // namespace proreff::app
