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

    void drawPanels(Studio& s) override {
        drawScenePanel(s);
        drawHeatmapPanel(s);
        drawColorBar(s);
        if (Coloring* c = s.coloring(); c && s.hasData()) c->drawWindows(s);
        drawPickInspector(s);
        drawObjectLabels(s);
    }

    /// The Scene and Colour panels' column (panels_scene.cpp, panels_heatmap.cpp): the views
    /// start beside it, so no panel covers a view.
    int panelColumn(const Studio&) const override { return 316; }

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
    std::vector<std::unique_ptr<Coloring>> colorings_;
};

}  // namespace

std::unique_ptr<StudioMode> makeExploreMode() {
    return std::make_unique<ExploreMode>();
}

}  // namespace proreff::app
