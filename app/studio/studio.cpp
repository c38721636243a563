#include "app/studio/studio.h"

#include "app/studio/agents_mode.h"
#include "app/studio/explore_mode.h"
#include "app/studio/file_dialog.h"

#include <fmt/core.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include "app/studio/human_mode.h"
#include "core/errors.h"
#include "core/geometry/picking.h"
#include "core/viz/image_ops.h"
#include "renderer/render_target.h"

namespace proreff::app {

Studio::Studio(const StudioOptions& options, bool headless) : options_(options) {
    const std::string backend = headless ? "osmesa" : options.backend;
    context_ = createContext(backend, options.width, options.height);
    frameStats_.renderer = context_->description();
    view_ = std::make_unique<SceneView>();
    fileDialog_ = std::make_unique<FileDialog>();
    auto explore = std::make_unique<ExploreMode>();
    explore_ = explore.get();
    modes_.push_back(std::move(explore));
    auto agents = std::make_unique<AgentsMode>();
    agents_ = agents.get();
    modes_.push_back(std::move(agents));
    initImGui();
    if (options.human) {  // only what an agent sees: no scene is loaded
        auto human = std::make_unique<HumanMode>(options);
        human_ = human.get();
        modes_.push_back(std::move(human));
        mode_ = int(modes_.size()) - 1;
        if (!options.participant.empty()) human_->setParticipant(*this, options.participant);
    }
    const bool withAgents =
        !options.human && (!options.runs.empty() || !options.challenges.empty());
    if (!options.human && !options.data.empty()) {
        // The window opens at once; the building loads off the UI thread (the agents mode
        // loads its challenge's building instead of the folder's first).
        data_.folder = openDataFolder(options.data);
        if (!options.scan.empty()) requireScan(data_.folder, options.scan);
        if (!withAgents)
            selectScan(options.scan.empty() ? data_.folder.scans.front() : options.scan);
    }
    if (withAgents) {
        agents_->open(*this);
        enterMode(*agents_);
    }
    lastFrame_ = std::chrono::steady_clock::now();
}

Studio::~Studio() {
    context_->makeCurrent();
    ImGui_ImplOpenGL3_Shutdown();
    if (glfwBackend_) ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext(imgui_);
    view_.reset();
}

void Studio::initImGui() {
    IMGUI_CHECKVERSION();
    imgui_ = ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;
    ImGui::StyleColorsDark();
    ImGui::GetStyle().WindowRounding = 3.f;
    ImGui::GetStyle().WindowMinSize = ImVec2(16.f, 16.f);  // the status bar is one line tall
    if (context_->glfwWindow()) {
        glfwBackend_ = ImGui_ImplGlfw_InitForOpenGL(context_->glfwWindow(), true);
    }
    if (!ImGui_ImplOpenGL3_Init("#version 330")) {
        throw std::runtime_error("ImGui's OpenGL3 backend did not initialise");
    }
}

void Studio::notify(const std::string& message) {
    state_.message = message;
    std::FILE* out = options_.noticesOnStderr ? stderr : stdout;
    fmt::print(out, "{}\n", message);
    std::fflush(out);
}

StudioLayout Studio::layout() const {
    const StudioMode& m = mode();
    return dockLayout(float(context_->width()), float(context_->height()), m.dock(*this),
                      m.viewportCount(*this), state_.ui);
}

std::vector<Viewport> Studio::viewports() const {
    const float h = float(context_->height());
    std::vector<Viewport> out;
    for (const Rect& r : layout().views) {
        const int x = int(std::lround(r.x)), y = int(std::lround(r.y));
        out.push_back({x, int(std::lround(h - r.bottom())), std::max(1, int(r.w)),
                       std::max(1, int(std::lround(r.bottom())) - y)});
    }
    return out;
}

void Studio::addViewBox(const std::string& name, const Rect& rect, const std::string& host) {
    uiBoxes_.push_back({name, rect, host});
}

HumanMode& Studio::human() {
    if (!human_) throw UsageError("not in the human mode (proreff view --human)");
    return *human_;
}

void Studio::frame() {
    context_->makeCurrent();
    context_->pollEvents();
    pollBackground();
    ImGuiIO& io = ImGui::GetIO();
    const auto now = std::chrono::steady_clock::now();
    const auto t0 = now;
    io.DeltaTime = std::max(1e-4f, std::chrono::duration<float>(now - lastFrame_).count());
    lastFrame_ = now;
    ImGui_ImplOpenGL3_NewFrame();
    if (glfwBackend_) {
        ImGui_ImplGlfw_NewFrame();
    } else {
        io.DisplaySize = ImVec2(float(context_->width()), float(context_->height()));
    }
    ImGui::NewFrame();
    if (glfwBackend_) handleMouse();
    if (glfwBackend_ && !mode().ownsKeyboard()) handleKeys();
    uiBoxes_.clear();
    if (state_.ui) drawUi();
    ImGui::Render();

    syncScene();
    const int w = context_->width(), h = context_->height();
    bindDefaultFramebuffer(w, h);
    clearBound({0.12f, 0.12f, 0.14f});
    const auto vps = viewports();
    for (size_t i = 0; i < vps.size(); ++i) mode().drawViewport(*this, int(i), vps[i]);
    bindDefaultFramebuffer(w, h);
    if (state_.ui) ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    if (grab_) *grab_ = readDefaultFramebufferRgb(w, h), grab_ = nullptr;
    if (capture_) {  // the screenshot button and key: the frame drawn, nothing waits
        writePng(capture_->string(), readDefaultFramebufferRgb(w, h));
        notify(fmt::format("wrote {}", capture_->string()));
        capture_.reset();
    }
    context_->swapBuffers();
    frameStats_.lastMs =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    ++frameStats_.frames;
}

void Studio::runWindow() {
    while (!context_->shouldClose() && !state_.quit) frame();
}

void Studio::screenshot(const std::filesystem::path& png, int settle) {
    writePng(png.string(), render(settle));
    notify(fmt::format("wrote {}", png.string()));
}

cv::Mat Studio::render(int settle) {
    this->settle();
    for (int i = 1; i < settle; ++i) frame();
    cv::Mat pixels;
    grab_ = &pixels;
    frame();
    return pixels;
}

}  // namespace proreff::app
