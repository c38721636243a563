#include "app/studio/studio_layout.h"

#include <algorithm>
#include <cmath>

namespace proreff::app {

bool Rect::overlaps(const Rect& o) const {
    return x < o.right() && o.x < right() && y < o.bottom() && o.y < bottom();
}

bool Rect::contains(const Rect& o) const {
    return o.x >= x && o.y >= y && o.right() <= right() && o.bottom() <= bottom();
}

StudioLayout dockLayout(float width, float height, const DockNeeds& needs, int views, bool showUi) {
    StudioLayout out;
    const int n = std::max(1, views);
    const DockNeeds d = showUi ? needs : DockNeeds{};
    const float left = std::floor(std::clamp(d.left, 0.f, width / 4));
    const float right = std::floor(std::clamp(d.right, 0.f, width / 4));
    const float above = std::max(1.f, showUi ? height - kStatusBarHeight : height);
    const float strip = std::floor(std::clamp(d.bottom, 0.f, 0.4f * above));
    out.status = {0, above, width, height - above};
    out.left = {0, 0, left, above};
    out.right = {width - right, 0, right, above};
    // Whole pixels, so views and panels meet edge to edge without rounding into each other.
    const float span = std::max(1.f, width - left - right);
    const float each = std::max(1.f, std::floor((span - kViewGap * float(n - 1)) / float(n)));
    for (int i = 0; i < n; ++i) {
        const float x = left + float(i) * (each + kViewGap);
        out.views.push_back({x, 0, each, above - strip});
        if (strip > 0) out.under.push_back({x, above - strip, each, strip});
    }
    return out;
}

std::vector<Rect> stackRects(const Rect& column, const std::vector<float>& heights) {
    std::vector<Rect> out;
    float fixed = 0;
    int shares = 0;
    for (float h : heights) h > 0 ? void(fixed += h) : void(++shares);
    const float share = shares ? std::max(0.f, column.h - fixed) / float(shares) : 0.f;
    float y = column.y;
    for (size_t i = 0; i < heights.size(); ++i) {
        float h = heights[i] > 0 ? heights[i] : share;
        if (i + 1 == heights.size()) h = column.bottom() - y;
        h = std::max(0.f, std::min(h, column.bottom() - y));
        out.push_back({column.x, y, column.w, h});
        y += h;
    }
    return out;
}

}  // namespace proreff::app
