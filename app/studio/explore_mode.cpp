// The explore mode: the scene, its layers and its colourings (app/studio/explore_colorings.h);
// side by side per field when colouring by the fields' prediction.
#include "app/studio/explore_colorings.h"
#include "app/studio/panels.h"
#include "app/studio/studio.h"

namespace proreff::app {

namespace {

class ExploreMode : public StudioMode {
  public:
    ExploreMode() : colorings_(makeExploreColorings()) {}

    const char* name() const override { return "explore"; }

    std::vector<Coloring*> colorings() const override {
        std::vector<Coloring*> out;
        for (const auto& c : colorings_) out.push_back(c.get());
        return out;
    }

    /// Left: Scene over Colour. Right: the colour bar, then the picked point and the
    /// colouring's window (the best cells) sharing what is left.
    void drawPanels(Studio& s) override {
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
            if (pick) drawPickInspector(s, slots[0]);
            if (table) c->drawWindow(s, slots.back());
        }
        drawObjectLabels(s);
    }

    /// The Scene and Colour panels on the left; the colour bar and inspectors on the right
    /// once a building is loaded. The views take the rest, so no panel covers a view.
    DockNeeds dock(const Studio& s) const override {
        return {kPanelColumn, s.hasData() ? kInspectorColumn : 0.f, 0.f};
    }

    int viewportCount(const Studio& s) const override {
        const Coloring* c = s.coloring();
        return c ? c->views(s) : 1;
    }

    std::string viewportTitle(const Studio& s, int i) const override {
        const Coloring* c = s.coloring();
        return c ? c->title(s, i) : "";
    }

    void drawViewport(Studio& s, int i, const Viewport& vp) override {
        Coloring* c = s.coloring();
        s.view().draw(vp, s.state().camera, s.state().layers, c ? c->quantity(s, i) : nullptr,
                      s.visibility(), s.visibilityVersion(), s.state().pointSize);
    }

  private:
    static constexpr float kPanelColumn = 316.f, kInspectorColumn = 300.f;
    std::vector<std::unique_ptr<Coloring>> colorings_;
};

}  // namespace

std::unique_ptr<StudioMode> makeExploreMode() {
    return std::make_unique<ExploreMode>();
}

}  // namespace proreff::app
