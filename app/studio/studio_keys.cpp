#include "app/studio/studio_keys.h"

#include <GLFW/glfw3.h>
#include <fmt/core.h>
#include <imgui.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <ctime>
#include <filesystem>

#include "app/studio/explore_mode.h"
#include "app/studio/scene_actions.h"
#include "app/studio/studio.h"
#include "core/errors.h"

namespace proreff::app {

namespace {

/// The mode's k-th colouring (1-based); UsageError when it has fewer.
void colour(Studio& s, int k) {
    const auto list = s.mode().colorings();
    if (k < 1 || size_t(k) > list.size())
        throw UsageError(
            fmt::format("the {} mode has {} colourings", s.mode().name(), list.size()));
    s.setColoring(list[size_t(k - 1)]->name());
}

}  // namespace

const std::vector<Shortcut>& studioShortcuts() {
    static const std::vector<Shortcut> keys{
        {GLFW_KEY_F1, "F1", "show / hide this help"},
        {'H', "H", "show / hide this help"},
        {'F', "F", "frame all (the visible points)"},
        {'P', "P", "screenshot (studio-DATE-TIME.png in the working folder)"},
        {'U', "U", "hide / show the panels"},
        {GLFW_KEY_ESCAPE, "Esc", "clear the pick"},
        {'1', "1", "colour by the mode's 1st colouring (explore: rgb; agents: similarity)"},
        {'2', "2", "colour by the 2nd (explore: pca; agents: cells)"},
        {'3', "3", "colour by the 3rd (explore: height)"},
        {'4', "4", "colour by the 4th (explore: similarity)"},
        {'5', "5", "colour by the 5th (explore: prediction)"},
        {'6', "6", "colour by the 6th (explore: cells)"},
        {GLFW_KEY_EQUAL, "+", "larger points"},
        {GLFW_KEY_MINUS, "-", "smaller points"},
    };
    return keys;
}

const Shortcut* findShortcut(const std::string& label) {
    std::string want = label;
    std::transform(want.begin(), want.end(), want.begin(), ::toupper);
    for (const Shortcut& k : studioShortcuts()) {
        std::string l = k.label;
        std::transform(l.begin(), l.end(), l.begin(), ::toupper);
        if (l == want) return &k;
    }
    return nullptr;
}

std::string screenshotName(const std::string& folder) {
    const auto now = std::chrono::system_clock::now();
    const std::time_t seconds = std::chrono::system_clock::to_time_t(now);
    const long ms =
        long(std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count() %
             1000);
    std::tm utc{};
    gmtime_r(&seconds, &utc);
    char stamp[32];
    std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", &utc);
    // Never over another's: two studios in one folder within a millisecond get -2, -3 ...
    const std::filesystem::path dir(folder);
    std::filesystem::path out = dir / fmt::format("studio-{}-{:03d}.png", stamp, ms);
    for (int k = 2; std::filesystem::exists(out); ++k)
        out = dir / fmt::format("studio-{}-{:03d}-{}.png", stamp, ms, k);
    return out.string();
}

void runShortcut(Studio& s, int key) {
    StudioState& st = s.state();
    switch (key) {
        case GLFW_KEY_F1:
        case 'H':
            st.help = !st.help;
            break;
        case 'F':
            frameAll(s);
            break;
        case 'P':
            s.requestScreenshot(screenshotName());
            break;
        case 'U':
            st.ui = !st.ui;
            break;
        case GLFW_KEY_ESCAPE:
            s.explore().clearPick(s);
            break;
        case '1':
        case '2':
        case '3':
        case '4':
        case '5':
        case '6':
            colour(s, key - '0');
            break;
        case GLFW_KEY_EQUAL:
            setPointSize(s, st.pointSize + 1);
            break;
        case GLFW_KEY_MINUS:
            setPointSize(s, st.pointSize - 1);
            break;
        default:
            throw UsageError(fmt::format("no shortcut for key {}", key));
    }
}

void drawHelpOverlay(Studio& s) {
    if (!s.state().help) return;
    const ImGuiIO& io = ImGui::GetIO();
    ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x / 2, io.DisplaySize.y / 2), ImGuiCond_Always,
                            ImVec2(0.5f, 0.5f));
    ImGui::SetNextWindowBgAlpha(0.92f);
    ImGui::Begin("Keyboard shortcuts (F1 or H closes)", &s.state().help,
                 ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoCollapse);
    if (ImGui::BeginTable("keys", 2, ImGuiTableFlags_RowBg)) {
        for (const Shortcut& k : studioShortcuts()) {
            if (k.key == 'H') continue;  // listed with F1
            ImGui::TableNextRow();
            ImGui::TableNextColumn();
            ImGui::TextUnformatted(k.key == GLFW_KEY_F1 ? "F1, H" : k.label);
            ImGui::TableNextColumn();
            ImGui::TextUnformatted(k.action);
        }
        ImGui::EndTable();
    }
    ImGui::Separator();
    ImGui::TextUnformatted("Mouse: left drag orbits, right or middle drag pans, the wheel zooms,");
    ImGui::TextUnformatted("a left click picks the point under the cursor.");
    ImGui::End();
}

}  // namespace proreff::app
