#pragma once
// A colouring: one entry of a mode's "colour by" list (rgb, similarity, cells ...). It owns what
// it shows: its point quantities (app/studio/point_quantity.h: values, map and range), the state
// it computes them from and its background jobs. It says whether it can be shown now, how many
// views it wants side by side and which quantity each view shows; the studio tells it when the
// cloud or the fields change, takes its jobs in every frame and waits for them in settle().
#include <string>
#include <vector>

#include "app/studio/background_jobs.h"
#include "app/studio/studio_layout.h"
#include "core/pcl/cloud_file.h"
#include "core/viz/value_range.h"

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

    /// Another cloud is shown (a building, an encoder): what was computed for the old one goes;
    /// the quantities keep their maps and ranges. Its jobs have been waited for. Default none.
    virtual void onScene(Studio&) {}
    /// The fields were loaded again (opened, dropped): what they computed goes. Default none.
    virtual void onFields(Studio&) {}
    /// The per-point scalars a cloud export writes for it (one value a cloud point each).
    /// Default none.
    virtual std::vector<CloudScalar> exportScalars(const Studio&) const { return {}; }

    /// Takes in its finished background work (every frame); with wait, waits for all of it.
    /// An error of a job without its own handler is rethrown.
    void settle(bool wait = true);
    /// What it computes in the background ("" when nothing): the status bar shows it.
    std::string busyWith() const { return jobs_.labels(); }
    /// True when none of its jobs runs.
    bool idle() const { return jobs_.empty(); }

    /// The quantities its views show now (nulls left out).
    std::vector<PointQuantity*> shownQuantities(Studio& studio);
    /// Every view's colour map; UsageError listing the maps, or for a colouring of colours
    /// (rgb, pca: no map, no range).
    void setColormap(Studio& studio, const std::string& map);
    /// A manual range on every view. UsageError unless finite and lo < hi.
    void setRange(Studio& studio, float lo, float hi);
    /// Every view's range fitted again: Auto, or Percentile between low and high (0-100); a
    /// notice says the first view's new range.
    void setRangeFit(Studio& studio, RangeFit fit, float low = 2.f, float high = 98.f);

  protected:
    BackgroundJobs jobs_;  ///< what it computes off the UI thread
};

/// The studio's shown colouring (Studio::coloring()); UsageError naming the mode when it colours
/// nothing.
Coloring& shownColoring(Studio& studio);
/// Brings the shown colouring's first view up to date (it starts what it computes on first
/// use); nothing without a cloud or for a mode without colourings.
void refreshShownColoring(Studio& studio);

}  // namespace proreff::app
