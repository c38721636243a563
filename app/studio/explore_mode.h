#pragma once
// The explore mode: the scene with its layers and its colourings (app/studio/explore_colorings.h,
// similarity_coloring.h, prediction_coloring.h, cells_coloring.h), one viewport, or one per
// field when colouring by the fields' prediction. Its actions are the text query, the pick and
// the pick's radius; the colourings own what those compute.
#include <memory>
#include <string>
#include <vector>

#include "app/studio/cells_coloring.h"
#include "app/studio/explore_colorings.h"
#include "app/studio/prediction_coloring.h"
#include "app/studio/similarity_coloring.h"
#include "app/studio/studio_mode.h"

namespace proreff::app {

class ExploreMode : public StudioMode {
  public:
    ExploreMode();
    const char* name() const override { return "explore"; }
    std::vector<Coloring*> colorings() const override;
    /// Left: Scene over Colour. Right: the colour bar, then the picked point and the
    /// colouring's window (the best cells) sharing what is left.
    void drawPanels(Studio& s) override;
    /// The Scene and Colour panels on the left; the colour bar and inspectors on the right once
    /// a building is loaded. The views take the rest, so no panel covers a view.
    DockNeeds dock(const Studio& s) const override;
    int viewportCount(const Studio& s) const override;
    std::string viewportTitle(const Studio& s, int i) const override;
    void drawViewport(Studio& s, int i, const Viewport& vp) override;

    // Actions (the UI and scripts call these). Each throws UsageError on a bad argument.
    /// Text query through the cloud's text side; shows the similarity (the cells colouring
    /// stays and scores the new query).
    void setQuery(Studio& s, const std::string& text);
    /// Picks at a pixel of the window (y down); false when no point is there.
    bool pickPixel(Studio& s, float x, float y);
    /// Picks point i of the cloud: the similarity to its embedding, and with fields their
    /// predictions around it when they are in.
    void pickPoint(Studio& s, size_t index);
    void clearPick(Studio& s);
    /// The radius around the pick the fields predict within (metres, > 0).
    void setRadius(Studio& s, float metres);
    /// Writes the shown points as a .pcd or .ply cloud (core/pcl/cloud_file.h) with their image
    /// colours and every colouring's exportScalars, off the UI thread (Studio::runInBackground):
    /// the notice comes when it is written.
    void exportCloud(Studio& s, const std::filesystem::path& file);

    RgbColoring& rgb() { return *rgb_; }
    const PcaColoring& pca() const { return *pca_; }
    HeightColoring& height() { return *height_; }
    const SimilarityColoring& similarity() const { return *similarity_; }
    const PredictionColoring& prediction() const { return *prediction_; }
    CellsColoring& cells() { return *cells_; }
    const CellsColoring& cells() const { return *cells_; }

    static constexpr float kPanelColumn = 316.f, kInspectorColumn = 300.f;

  private:
    std::unique_ptr<PcaColoring> pca_;
    std::unique_ptr<RgbColoring> rgb_;
    std::unique_ptr<HeightColoring> height_;
    std::unique_ptr<SimilarityColoring> similarity_;
    std::unique_ptr<PredictionColoring> prediction_;
    std::unique_ptr<CellsColoring> cells_;
};

}  // namespace proreff::app
