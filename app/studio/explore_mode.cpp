#include "app/studio/explore_mode.h"

#include "app/studio/panels.h"
#include "app/studio/studio.h"

namespace proreff::app {

ExploreMode::ExploreMode()
    : pca_(std::make_unique<PcaColoring>()),
      rgb_(std::make_unique<RgbColoring>(*pca_)),
      height_(std::make_unique<HeightColoring>()),
      similarity_(std::make_unique<SimilarityColoring>()),
      prediction_(std::make_unique<PredictionColoring>()),
      cells_(std::make_unique<CellsColoring>(*similarity_)) {}

std::vector<Coloring*> ExploreMode::colorings() const {
    return {rgb_.get(),        pca_.get(),        height_.get(),
            similarity_.get(), prediction_.get(), cells_.get()};
}

void ExploreMode::drawPanels(Studio& s) {
    const StudioLayout l = s.layout();
    const auto left = stackRects(l.left, {s.hasData() ? 0.56f * l.left.h : l.left.h, 0});
    drawScenePanel(s, left[0]);
    drawHeatmapPanel(s, left[1]);
    if (s.hasData()) {
        Rect rest = l.right;
        const float bar = drawColorBar(s, rest);
        rest.y += bar;
        rest.h -= bar;
        Coloring* c = s.coloring();
        const bool table = c && c->hasWindow(s), pick = s.state().pick.has_value();
        const auto slots = stackRects(rest, std::vector<float>(size_t(table) + pick, 0.f));
        if (pick) drawPickInspector(s, *this, slots[0]);
        if (table) c->drawWindow(s, slots.back());
    }
    drawObjectLabels(s);
}

DockNeeds ExploreMode::dock(const Studio& s) const {
    return {kPanelColumn, s.hasData() ? kInspectorColumn : 0.f, 0.f};
}

int ExploreMode::viewportCount(const Studio& s) const {
    const Coloring* c = s.coloring();
    return c ? c->views(s) : 1;
}

std::string ExploreMode::viewportTitle(const Studio& s, int i) const {
    const Coloring* c = s.coloring();
    return c ? c->title(s, i) : "";
}

void ExploreMode::drawViewport(Studio& s, int i, const Viewport& vp) {
    Coloring* c = s.coloring();
    s.view().draw(vp, s.state().camera, s.state().layers, c ? c->quantity(s, i) : nullptr,
                  s.visibility(), s.visibilityVersion(), s.state().pointSize);
}

}  // namespace proreff::app
