#pragma once
// A colouring: one entry of a mode's "colour by" list (rgb, similarity, cells ...). It says
// whether it can be shown now, how many views it wants side by side, and which point quantity
// each view shows (app/studio/point_quantity.h); the quantities own values, map and range.
#include <string>

#include "app/studio/studio_layout.h"

namespace proreff::app {

class PointQuantity;
class Studio;

class Coloring {
  public:
    virtual ~Coloring() = default;
    /// Its name in the list, the `color` action and the shortcuts.
    virtual const char* name() const = 0;
    /// Why it cannot be shown now ("" when it can): `color` throws UsageError with it.
    virtual std::string unavailable(const Studio&) const { return ""; }
    /// Views side by side. Default 1.
    virtual int views(const Studio&) const { return 1; }
    /// The quantity view i shows, brought up to date (computed on first use, range fitted to the
    /// shown points); null when there is none yet (the points are drawn grey).
    virtual PointQuantity* quantity(Studio& studio, int view) = 0;
    /// The title over view i ("": none).
    virtual std::string title(const Studio&, int view) const { return ""; }
    /// The colour bar's two caption lines ("": none).
    virtual std::string caption() const { return ""; }
    virtual std::string caption2() const { return ""; }
    /// Its own controls in the Colour panel (the cells: field and level). Default none.
    virtual void drawControls(Studio&) {}
    /// True when it has a window of its own to show now (the cells: the best cells' table, once
    /// scored). Default false.
    virtual bool hasWindow(const Studio&) const { return false; }
    /// Draws that window docked in `slot` (window pixels).
    virtual void drawWindow(Studio&, const Rect& slot) {}
};

}  // namespace proreff::app
