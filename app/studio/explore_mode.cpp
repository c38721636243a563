// The explore mode: the scene, its layers and heatmaps; side by side per field when colouring by
// the fields' prediction.
#include <fmt/core.h>

#include "app/studio/panels.h"
#include "app/studio/studio.h"

namespace proreff::app {

namespace {

class ExploreMode : public StudioMode {
  public:
    const char* name() const override { return "explore"; }
    bool scoresCellMap() const override { return true; }

    void drawPanels(Studio& s) override {
        drawScenePanel(s);
        drawHeatmapPanel(s);
        drawColorBar(s);
        drawCellTable(s);
        drawPickInspector(s);
        drawObjectLabels(s);
    }

    /// The Scene and Colour panels' column (panels_scene.cpp, panels_heatmap.cpp): the views
    /// start beside it, so no panel covers a view.
    int panelColumn(const Studio&) const override { return 316; }

    int viewportCount(const Studio& s) const override {
        return sideBySide(s) ? int(s.fields().size()) : 1;
    }

    std::string viewportTitle(const Studio& s, int i) const override {
        const StudioState& st = s.state();
        if (st.color == ColorMode::Prediction && size_t(i) < s.fields().size()) {
            const std::string head = fmt::format("{}: predicted vs observed within {:.1f} m",
                                                 s.fields()[size_t(i)].label, st.radius);
            if (size_t(i) >= s.predictionStats().size()) return head + " (computing)";
            const PredictionStats& p = s.predictionStats()[size_t(i)];
            return fmt::format("{}: mean cos {:.3f} over {} points; colours {:.2f} to {:.2f}", head,
                               p.mean, p.points, p.lo, p.hi);
        }
        if (st.color == ColorMode::Cells && size_t(st.level) < s.levelRadii().size()) {
            const double r = s.levelRadii()[size_t(st.level)];
            if (!s.cellScores())
                return fmt::format(
                    "cells, r = {:.1f} m: {}", r,
                    s.busyWith().find("cells") != std::string::npos ? "scoring..." : "no scores");
            return fmt::format("Wasserstein D of the cells for \"{}\", r = {:.1f} m", st.queryText,
                               r);
        }
        if (st.color == ColorMode::Similarity) {
            if (!st.queryText.empty()) return fmt::format("similarity to \"{}\"", st.queryText);
            if (st.pick) return fmt::format("similarity to point {}", st.pick->index);
        }
        return "";
    }

    void drawViewport(Studio& s, int i, const Viewport& vp) override {
        const size_t slot = sideBySide(s) ? size_t(i) : 0;
        s.view().draw(vp, s.state().camera, s.state().layers, slot);
    }

  private:
    static bool sideBySide(const Studio& s) {
        return s.state().color == ColorMode::Prediction && s.fields().size() > 1;
    }
};

}  // namespace

std::unique_ptr<StudioMode> makeExploreMode() {
    return std::make_unique<ExploreMode>();
}

}  // namespace proreff::app
