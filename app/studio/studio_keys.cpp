#include "app/studio/studio_keys.h"

#include <GLFW/glfw3.h>
#include <fmt/core.h>
#include <imgui.h>

#include <algorithm>
#include <cctype>
#include <ctime>
#include <filesystem>

#include "app/studio/studio.h"
#include "core/errors.h"

namespace proreff::app {

namespace {

void colour(Studio& s, ColorMode m) {
    s.setColorMode(m);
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
        {'1', "1", "colour by rgb"},
        {'2', "2", "colour by pca"},
        {'3', "3", "colour by height"},
        {'4', "4", "colour by similarity"},
        {'5', "5", "colour by prediction"},
        {'6', "6", "colour by cells"},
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
    const std::time_t now = std::time(nullptr);
    std::tm utc{};
    gmtime_r(&now, &utc);
    char stamp[32];
    std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", &utc);
    return (std::filesystem::path(folder) / fmt::format("studio-{}.png", stamp)).string();
}

void runShortcut(Studio& s, int key) {
    StudioState& st = s.state();
    switch (key) {
        case GLFW_KEY_F1:
        case 'H':
            st.help = !st.help;
            break;
        case 'F':
            s.frameAll();
            break;
        case 'P':
            s.requestScreenshot(screenshotName());
            break;
        case 'U':
            st.ui = !st.ui;
            break;
        case GLFW_KEY_ESCAPE:
            s.clearPick();
            break;
        case '1':
            colour(s, ColorMode::Rgb);
            break;
        case '2':
            colour(s, ColorMode::Pca);
            break;
        case '3':
            colour(s, ColorMode::Height);
            break;
        case '4':
            colour(s, ColorMode::Similarity);
            break;
        case '5':
            colour(s, ColorMode::Prediction);
            break;
        case '6':
            colour(s, ColorMode::Cells);
            break;
        case GLFW_KEY_EQUAL:
            s.setPointSize(st.pointSize + 1);
            break;
        case GLFW_KEY_MINUS:
            s.setPointSize(st.pointSize - 1);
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
