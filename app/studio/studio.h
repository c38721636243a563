#pragma once
// Studio: the `proreff view` application. It owns the GL context (window or OSMesa), Dear ImGui,
// the loaded scene and fields, the view state and the modes; frame() renders one frame (scene +
// UI) and every user or scripted action goes through its methods, so the UI and scripts agree.
#include <chrono>
#include <filesystem>
#include <functional>
#include <future>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/studio/coloring.h"
#include "app/studio/point_quantity.h"
#include "app/studio/scene_data.h"
#include "app/studio/scene_view.h"
#include "app/studio/studio_mode.h"
#include "app/studio/studio_options.h"
#include "app/studio/studio_state.h"
#include "core/data/text_side.h"
#include "core/field/field_io.h"
#include "core/search/cell_score_map.h"
#include "renderer/gl_context.h"

struct ImGuiContext;
namespace cv {
class Mat;
}

namespace proreff::app {

/// A field's prediction around the pick: the mean cosine over the points within the radius (its
/// quantity has its own colour range, so a view never saturates on another's).
struct PredictionStats {
    size_t points = 0;
    double mean = 0;
};

/// The point quantities the studio computes over the loaded cloud: the explore colourings show
/// them, the pick inspector reads them, the cloud export writes every scalar one.
struct StudioQuantities {
    PointQuantity rgb{"rgb"}, pca{"pca"}, height{"height"};
    /// To the text query or the picked point. Manual range [0, 0.7] (cosine).
    PointQuantity similarity{"similarity", RangeFit::Manual, {0.f, 0.7f}};
    /// Per field: predicted vs observed around the pick (2nd to 98th percentile range).
    std::vector<PointQuantity> prediction;
    /// Per context level: the Wasserstein D of each point's cell (auto range, low D bright).
    std::vector<PointQuantity> cells;
};

/// A trained field shown by the studio, with the label of its viewport ("aligned", "base").
struct StudioField {
    std::string label;
    std::filesystem::path path;
    LoadedField loaded;
};

class AgentsMode;
class FileDialog;
class HumanMode;

class Studio {
  public:
    /// Creates the context (headless: `osmesa`) and ImGui, loads the data folder and the fields.
    /// Throws DataError / UsageError for bad input, std::runtime_error without a GL context.
    Studio(const StudioOptions& options, bool headless);
    ~Studio();
    Studio(const Studio&) = delete;
    Studio& operator=(const Studio&) = delete;

    /// Renders one frame: input (window), panels, viewports, UI; swaps.
    void frame();
    /// Frames until the window closes or quit() (window backends).
    void runWindow();
    /// Waits for the background work (settle()), renders `settle` frames and writes the last as
    /// a PNG (UI included when it is on).
    void screenshot(const std::filesystem::path& png, int settle = 3);
    /// Writes the next frame drawn as a PNG (the screenshot button and key; nothing waits).
    void requestScreenshot(const std::filesystem::path& png) { capture_ = png; }
    /// As screenshot(), but returns the last frame's pixels (RGB, 8 bits, rows top-down) for
    /// in-process tests.
    cv::Mat render(int settle = 3);

    // Actions (the UI and scripts call these). Each throws UsageError on a bad argument.
    /// Loads `scan` of the open data folder off the UI thread: the current scene stays (the
    /// status bar says "loading scan S") until the new one is shown, on a later frame or by
    /// settle(); `then` runs after it (UI thread). UsageError for a scan the folder does not
    /// list (at once); a load's error goes to the status bar (frames) or is rethrown by
    /// settle(). A request while another loads waits for that one first.
    void selectScan(const std::string& scan, std::function<void()> then = {});
    /// Shows a loaded scene (UI thread): uploads it, loads the fields for it (a field that does
    /// not fit it is an error, or with dropBadFields dropped with a notice), frames it.
    void showScene(SceneData&& scene, bool dropBadFields = false);
    void selectEncoder(const std::string& encoder);
    /// Shows the mode's colouring `name`. Throws UsageError for a name the mode does not list,
    /// or with the colouring's reason when it cannot be shown now.
    void setColoring(const std::string& name);
    /// The shown colouring: the mode's one named state().color, else its first; null for a mode
    /// without colourings.
    Coloring* coloring() const;
    /// The quantities the shown colouring's views show (nulls left out).
    std::vector<PointQuantity*> shownQuantities();
    /// Text query through the world encoder; switches to similarity colouring.
    void setQuery(const std::string& text);
    /// Picks at a pixel of the window (y down); returns false when no point is there.
    bool pickPixel(float x, float y);
    /// Picks point i of the cloud: its embedding becomes the query (the field's prediction
    /// when fields are loaded).
    void pickPoint(size_t index);
    void clearPick();
    /// -1: all floors.
    void setFloor(int floor);
    void setLayer(const std::string& name, bool on);
    void setCamera(float yaw, float pitch, float distance);
    void flyTo(const std::string& viewpoint);
    /// Flies the camera to the cell of `rank` (1 = the lowest D at the current level, as the
    /// cells table numbers them). UsageError without cell scores or for a rank out of range.
    void flyToCell(int rank);
    // The shown colouring's quantities (every view of it). UsageError for a colouring of
    // colours (rgb, pca: no map, no range).
    void setColormap(const std::string& name);
    /// A manual range.
    void setRange(float lo, float hi);
    /// The range fitted again: Auto, or Percentile between low and high (0-100).
    void setRangeFit(RangeFit fit, float low = 2.f, float high = 98.f);
    void setRadius(float metres);
    /// Hides points higher than `height` above their floor (on) or shows them all (off).
    void setCeilingCut(bool on, float height);
    /// Pixel size of the points (>= 1).
    void setPointSize(float pixels);
    /// Leaves the current mode and enters `name` (what the user picks). UsageError when unknown.
    void setMode(const std::string& name);
    /// Makes `mode` (one of modes()) the current one; its actions do this before they run.
    void enterMode(StudioMode& mode);
    /// Fits the camera to the visible points (or the building).
    void frameAll();
    /// Writes the shown points as a .pcd or .ply cloud (core/pcl/cloud_file.h) with their image
    /// colours and every computed scalar (similarity, predictions, cell D per level), off the UI
    /// thread: the notice comes when it is written; an error goes to the status bar (frames) or
    /// is rethrown by settle().
    void exportCloud(const std::filesystem::path& file);
    /// The context level the cells colouring shows (0-based into levelRadii()). Throws
    /// UsageError naming the valid range.
    void setLevel(int level);
    /// The field the cells colouring scores with (index into fields(); -1: the aligned one, else
    /// the last). Throws UsageError when out of range.
    void setCellField(int index);

    // Opening at run time (the file dialog and scripts). On failure the studio keeps what it
    // had and the error (DataError naming the file, UsageError) is rethrown.
    /// Opens a data folder (its first scan, the current encoder when the scan has it).
    void openData(const std::filesystem::path& root);
    /// Loads a trained field as the model (or, with base, the field shown beside it).
    void openField(const std::filesystem::path& file, bool base = false);
    /// Replays a `proreff search` run folder in the agents mode (needs a data folder).
    void openRuns(const std::filesystem::path& runs);
    /// The file dialog of the scene panel (drawn with the UI).
    FileDialog& fileDialog() { return *fileDialog_; }

    /// Where point i lands in the window (pixels, y down) in the first viewport; nullopt when
    /// it is off screen.
    std::optional<Eigen::Vector2f> pointPixel(size_t index) const;

    const StudioOptions& options() const { return options_; }
    StudioState& state() { return state_; }
    const StudioState& state() const { return state_; }
    const SceneData& data() const { return data_; }
    SceneView& view() { return *view_; }
    const std::vector<StudioField>& fields() const { return fields_; }
    /// The shown prediction's figures per field (empty before the first prediction).
    const std::vector<PredictionStats>& predictionStats() const { return predictionStats_; }
    /// The ProReFF parameters of the cells colouring (the agent's defaults) and its levels' radii.
    const AgentParams& cellParams() const { return cellParams_; }
    const std::vector<double>& levelRadii() const { return cellParams_.radii; }
    /// The field of the cells colouring (index into fields()); -1 when none is loaded.
    int cellField() const;
    /// The whole-cloud cell scores of the current text query and cell field; null when there
    /// are none (no field, no text query, or not computed yet).
    const CellLevelScores* cellScores() const { return cellScores_ ? &*cellScores_ : nullptr; }
    /// Starts scoring the cells when the query or field changed (a notice says why there are
    /// none, or how long they took); the explore cells colouring calls it.
    void refreshCellScores();
    const std::vector<std::unique_ptr<StudioMode>>& modes() const { return modes_; }
    StudioMode& mode() { return *modes_[size_t(mode_)]; }
    const StudioMode& mode() const { return *modes_[size_t(mode_)]; }
    /// The agents mode (every studio has one).
    AgentsMode& agents() { return *agents_; }
    /// The human mode. Throws UsageError when the studio was not started with --human.
    HumanMode& human();
    GlContext& context() { return *context_; }
    const std::string& rendererName() const { return renderer_; }
    double lastFrameMs() const { return frameMs_; }
    size_t frameCount() const { return frames_; }
    const StudioQuantities& quantities() const { return quantities_; }
    StudioQuantities& quantities() { return quantities_; }
    /// The floor / ceiling-cut mask of the points (empty: all shown) and a counter bumped on
    /// every change of it.
    const std::vector<uint8_t>& visibility() const { return visible_; }
    size_t visibilityVersion() const { return visibilityVersion_; }
    /// The window's docked split for the current mode (its dock() needs and view count).
    StudioLayout layout() const;
    /// Viewport rectangles of the current mode, left to right (layout().views in GL's rows).
    std::vector<Viewport> viewports() const;
    /// What the last frame drew, in window pixels: every panel (ImGui window, "panel: NAME";
    /// popups, tooltips and child windows left out), every view ("view: N", or the mode's own,
    /// with the window it lies in as `host`) and every view title ("title: N").
    const std::vector<UiBox>& uiBoxes() const { return uiBoxes_; }
    /// A view the mode draws inside one of its windows (the human mode's panorama): recorded in
    /// this frame's uiBoxes with that window as its host.
    void addViewBox(const std::string& name, const Rect& rect, const std::string& host);
    /// A line for the status bar and stdout ("query kettle: max 0.71 at point 123").
    void notify(const std::string& message);
    /// Computes colours for `q` off the UI thread (`work` reads only the loaded cloud and
    /// files): q draws grey and the status bar says `label` until they are in. When work
    /// throws, `failed` gets the message (UI thread). A request while one runs waits for it;
    /// a request for the quantity being computed does nothing.
    void computeColors(PointQuantity& q, std::string label,
                       std::function<std::vector<Eigen::Vector3f>()> work,
                       std::function<void(const std::string&)> failed = {});
    /// Waits for the background work (a pick's field predictions, the mode's jobs) and shows
    /// its result; a script runs it after every action, so scripts see each action complete.
    void settle();
    /// What runs in the background ("" when nothing): the status bar shows it.
    std::string busyWith() const;
    bool hasData() const { return !data_.scan.empty(); }
    /// True while a building loads (selectScan, openData).
    bool loading() const { return loadJob_.has_value(); }

  private:
    void initImGui();
    void loadFields();
    void uploadScene();
    void refreshVisibility();
    /// Brings the shown colouring's first quantity up to date (computes it on first use; the
    /// cells colouring starts its scoring).
    void refreshColoring();
    void refreshOverlays();
    void handleMouse();
    /// The keyboard shortcuts of studio_keys.h (window backends, when the mode does not own the
    /// keyboard and no text field has it).
    void handleKeys();
    void drawUi();
    /// Starts the fields' predictions around the pick off the UI thread (or, while one runs,
    /// marks it stale: the last pick and radius are computed when it ends, slider drags
    /// coalesce).
    void requestPrediction();
    /// Shows a finished prediction job (or restarts it when the pick or radius moved on); with
    /// `wait`, blocks until it has finished.
    void finishPrediction(bool wait);
    /// Shows finished cell scores (with `wait`, waits for them).
    void finishCells(bool wait);
    /// Takes in computed colours (with `wait`, waits for them).
    void finishColors(bool wait);
    /// Says a written export (with `wait`, waits for it); its error is rethrown or, without
    /// `rethrow`, goes to the status bar.
    void finishExport(bool wait, bool rethrow);
    /// Shows a loaded scene (with `wait`, waits for it; then a load error is rethrown, else it
    /// goes to the status bar).
    void finishLoad(bool wait);
    /// Starts loading `scan` of the data folder `root` (selectScan, openData).
    void loadScene(const std::filesystem::path& root, const std::string& scan, bool dropBadFields,
                   std::function<void()> then);
    /// Waits for every background job of the studio (not the mode's): whatever replaces the
    /// cloud, the fields or the cell map calls it first.
    void waitBackground();
    void notifyLoaded();

    std::unique_ptr<FileDialog> fileDialog_;
    StudioOptions options_;
    std::unique_ptr<GlContext> context_;
    ImGuiContext* imgui_ = nullptr;
    bool glfwBackend_ = false;
    std::string renderer_;
    SceneData data_;
    std::unique_ptr<SceneView> view_;
    std::unique_ptr<TextSide> textSide_;  ///< the loaded cloud's, made on the first query
    std::vector<StudioField> fields_;
    StudioState state_;
    std::vector<std::unique_ptr<StudioMode>> modes_;
    int mode_ = 0;
    AgentsMode* agents_ = nullptr;  ///< in modes_
    HumanMode* human_ = nullptr;    ///< in modes_ with --human
    StudioQuantities quantities_;
    std::vector<uint8_t> visible_;
    size_t visibilityVersion_ = 0;
    double frameMs_ = 0;
    size_t frames_ = 0;
    std::vector<UiBox> uiBoxes_;
    std::chrono::steady_clock::time_point lastFrame_;
    bool dragging_ = false;
    float dragDistance_ = 0;
    bool secondClick_ = false;  ///< the press was a double click's second
    std::optional<std::filesystem::path> capture_;
    cv::Mat* grab_ = nullptr;      ///< render(): where the next frame's pixels go
    Eigen::VectorXf queryVector_;  ///< the typed query's embedding (empty until one is typed)
    AgentParams cellParams_;
    int cellFieldChoice_ = -1;
    std::unique_ptr<CellScoreMap> cellMap_;  ///< of the loaded cloud; built on first use
    std::optional<CellLevelScores> cellScores_;
    std::string cellKey_;  ///< the inputs cellScores_ (or its absence notice) is for
    struct PredictionJob {
        std::future<std::vector<std::vector<float>>> result;  ///< per field
        size_t pick = 0;
        float radius = 0;
    };
    std::optional<PredictionJob> prediction_;
    struct CellResult {
        std::unique_ptr<CellScoreMap> map;  ///< the map, handed back (its clusters cached)
        CellLevelScores scores;
        double mapMs = 0, ms = 0;
    };
    struct CellJob {
        std::future<CellResult> result;
        int field = 0;
        std::string key, query;  ///< cellKey_ and the text query it scores
    };
    std::optional<CellJob> cellJob_;  ///< owns the cell map while it runs
    struct LoadJob {
        std::future<SceneData> result;
        std::string scan;
        bool dropBadFields = false;
        std::function<void()> then;
    };
    std::optional<LoadJob> loadJob_;
    struct ColorJob {
        std::future<std::vector<Eigen::Vector3f>> result;
        PointQuantity* target = nullptr;
        std::string label;
        std::function<void(const std::string&)> failed;
    };
    std::optional<ColorJob> colorJob_;  ///< reads the cloud: waitBackground() waits for it
    struct ExportJob {
        struct Done {
            std::vector<std::string> notices;
            std::vector<Eigen::Vector3f> rgb;  ///< the colours it read (kept for the rgb quantity)
        };
        std::future<Done> result;
        std::filesystem::path file;
    };
    std::optional<ExportJob> exportJob_;  ///< reads the cloud: waitBackground() waits for it
    std::vector<PredictionStats> predictionStats_;  ///< per field, of the shown prediction
};

/// The explore mode: the scene with its layers and heatmaps (one viewport, or one per field
/// when colouring by the fields' prediction).
std::unique_ptr<StudioMode> makeExploreMode();

}  // namespace proreff::app
