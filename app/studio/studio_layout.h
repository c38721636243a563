#pragma once
// The studio's docked layout: a left column of panels, the views side by side (with an optional
// strip of panels under them, one slot a view), a right column (colour bar, inspectors) and the
// status bar along the bottom. Pure geometry in window pixels (y down), so no panel is placed
// over a view and the layout test can check it (tests/studio/studio_layout_test.cpp).
#include <string>
#include <vector>

namespace proreff::app {

/// A rectangle in window pixels, y down.
struct Rect {
    float x = 0, y = 0, w = 0, h = 0;
    float right() const { return x + w; }
    float bottom() const { return y + h; }
    /// True when the interiors meet (touching edges do not overlap).
    bool overlaps(const Rect& o) const;
    /// True when o lies inside this rectangle (edges included).
    bool contains(const Rect& o) const;
};

/// What a mode docks around its views, in pixels; 0: nothing there.
struct DockNeeds {
    float left = 0;    ///< the panel column on the left
    float right = 0;   ///< the column on the right
    float bottom = 0;  ///< the strip under the views
};

/// The status bar's height along the bottom of the window.
constexpr float kStatusBarHeight = 24.f;
/// Pixels between two views side by side.
constexpr float kViewGap = 4.f;

struct StudioLayout {
    Rect left, right, status;
    std::vector<Rect> views;  ///< left to right
    std::vector<Rect> under;  ///< the strip's slot under each view (empty when needs.bottom = 0)
};

/// Splits a width x height window for `views` views (at least 1). The columns shrink, each to at
/// most a quarter of the width, and the strip to at most 40% of the height, so the views keep
/// the rest at any window size. With showUi false nothing is docked: the views share the whole
/// window.
StudioLayout dockLayout(float width, float height, const DockNeeds& needs, int views,
                        bool showUi = true);

/// Rectangles stacked from the top of `column`, one per height (a height <= 0 takes an equal share
/// of what the others leave; the last one ends at the column's bottom).
std::vector<Rect> stackRects(const Rect& column, const std::vector<float>& heights);

/// A named rectangle drawn in the last frame: a panel (ImGui window) or a view's title box.
struct UiBox {
    std::string name;
    Rect rect;
    std::string host;  ///< a view drawn inside a panel: that panel's name ("" otherwise)
};

}  // namespace proreff::app
