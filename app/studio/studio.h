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
#include <tuple>
#include <vector>

#include "app/studio/background_jobs.h"
#include "app/studio/coloring.h"
#include "app/studio/point_quantity.h"
#include "app/studio/scene_data.h"
#include "app/studio/scene_view.h"
#include "app/studio/studio_mode.h"
#include "app/studio/studio_options.h"
#include "app/studio/studio_state.h"
#include "core/field/field_io.h"
#include "core/search/agent_params.h"
#include "renderer/gl_context.h"

struct ImGuiContext;
namespace cv {
class Mat;
}

namespace proreff::app {

/// A trained field shown by the studio, with the label of its viewport ("aligned", "base").
struct StudioField {
    std::string label;
    std::filesystem::path path;
    LoadedField loaded;
};

class AgentsMode;
class ExploreMode;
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
    void selectEncoder(const std::string& encoder);
    /// Shows the mode's colouring `name`. Throws UsageError for a name the mode does not list,
    /// or with the colouring's reason when it cannot be shown now.
    void setColoring(const std::string& name);
    /// The shown colouring: the mode's one named state().color, else its first; null for a mode
    /// without colourings.
    Coloring* coloring() const;
    /// Leaves the current mode and enters `name` (what the user picks). UsageError when unknown.
    void setMode(const std::string& name);
    /// Makes `mode` (one of modes()) the current one; its actions do this before they run.
    void enterMode(StudioMode& mode);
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

    const StudioOptions& options() const { return options_; }
    StudioState& state() { return state_; }
    const StudioState& state() const { return state_; }
    const SceneData& data() const { return data_; }
    SceneView& view() { return *view_; }
    const std::vector<StudioField>& fields() const { return fields_; }
    const std::vector<std::unique_ptr<StudioMode>>& modes() const { return modes_; }
    StudioMode& mode() { return *modes_[size_t(mode_)]; }
    const StudioMode& mode() const { return *modes_[size_t(mode_)]; }
    /// The explore mode and the agents mode (every studio has both).
    ExploreMode& explore() { return *explore_; }
    AgentsMode& agents() { return *agents_; }
    /// The human mode. Throws UsageError when the studio was not started with --human.
    HumanMode& human();
    GlContext& context() { return *context_; }
    /// The GL renderer's name, the last frame's milliseconds and the frames drawn.
    struct FrameStats {
        std::string renderer;
        double lastMs = 0;
        size_t frames = 0;
    };
    const FrameStats& frameStats() const { return frameStats_; }
    /// The floor / ceiling-cut mask of the points (one byte a point, nonzero: shown), made
    /// again from the state when the floor, the cut or the scene changed; and a counter bumped
    /// on every change of it.
    const std::vector<uint8_t>& visibility() const;
    size_t visibilityVersion() const;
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
    /// Waits for the background work (the studio's jobs, every colouring's, the mode's) and
    /// shows its results; a script runs it after every action, so scripts see each action
    /// complete. A job's error is rethrown.
    void settle();
    /// The studio's own jobs (a building's load, an export): whatever replaces the cloud waits
    /// for them and for the colourings' (they read the cloud and the fields).
    BackgroundJobs& jobs() { return jobs_; }
    /// What runs in the background ("" when nothing): the status bar shows it.
    std::string busyWith() const;
    bool hasData() const { return !data_.scan.empty(); }
    /// True while a building loads (selectScan, openData).
    bool loading() const { return jobs_.running("load"); }

  private:
    void initImGui();
    void loadFields();
    /// Shows a loaded scene (UI thread): uploads it, loads the fields for it (a field that does
    /// not fit it is an error, or with dropBadFields dropped with a notice), frames it.
    void showScene(SceneData&& scene, bool dropBadFields = false);
    void uploadScene();
    /// Brings the floor's mesh and the overlays in step with the state (before a frame draws).
    void syncScene();
    /// The graph, cells, objects and pick marker overlays made again from the state.
    void refreshOverlays();
    void handleMouse();
    /// The keyboard shortcuts of studio_keys.h (window backends, when the mode does not own the
    /// keyboard and no text field has it).
    void handleKeys();
    void drawUi();
    /// Starts loading `scan` of the data folder `root` (selectScan, openData).
    void loadScene(const std::filesystem::path& root, const std::string& scan, bool dropBadFields,
                   std::function<void()> then);
    /// Every mode's colourings.
    std::vector<Coloring*> allColorings() const;
    /// Waits for the colourings' jobs and the export (they read the cloud and the fields):
    /// whatever replaces the cloud, the fields or the cell map calls it first.
    void waitBackground();
    /// Takes in the finished jobs of the studio and the colourings (each frame); an error goes
    /// to the status bar.
    void pollBackground();
    void notifyLoaded();

    std::unique_ptr<FileDialog> fileDialog_;
    StudioOptions options_;
    std::unique_ptr<GlContext> context_;
    ImGuiContext* imgui_ = nullptr;
    bool glfwBackend_ = false;
    SceneData data_;
    std::unique_ptr<SceneView> view_;
    std::vector<StudioField> fields_;
    StudioState state_;
    std::vector<std::unique_ptr<StudioMode>> modes_;
    int mode_ = 0;
    ExploreMode* explore_ = nullptr;  ///< in modes_
    AgentsMode* agents_ = nullptr;    ///< in modes_
    HumanMode* human_ = nullptr;      ///< in modes_ with --human
    FrameStats frameStats_;
    uint64_t sceneVersion_ = 0;  ///< bumped by every uploadScene()
    /// What visibility() was made for: the scene, floor, cut and cut height.
    using SceneKey = std::tuple<uint64_t, int, bool, float>;
    mutable std::vector<uint8_t> visible_;
    mutable bool allVisible_ = true;
    mutable std::optional<SceneKey> visibleFor_;
    mutable size_t visibilityVersion_ = 0;
    std::optional<std::pair<uint64_t, int>> meshFor_;  ///< the scene and floor of the mesh
    /// What the overlays show: the mask's version, the cells and objects layers, the pick.
    using OverlayKey = std::tuple<size_t, bool, bool, long>;
    std::optional<OverlayKey> overlaysFor_;
    std::vector<UiBox> uiBoxes_;
    std::chrono::steady_clock::time_point lastFrame_;
    bool dragging_ = false;
    float dragDistance_ = 0;
    bool secondClick_ = false;  ///< the press was a double click's second
    std::optional<std::filesystem::path> capture_;
    cv::Mat* grab_ = nullptr;  ///< render(): where the next frame's pixels go
    BackgroundJobs jobs_;      ///< declared last: destroyed (waited for) first
};

}  // namespace proreff::app
