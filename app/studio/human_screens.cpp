// The human mode's screens: ID entry, instructions, the challenge (panorama, markers, actions)
// and the end-of-session summary.
#include <fmt/core.h>
#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <numeric>
#include <vector>

#include "app/studio/human_mode.h"
#include "app/studio/human_state.h"
#include "app/studio/panels.h"
#include "app/studio/studio.h"
#include "core/geometry/marker_spread.h"
#include "core/search/human_summary.h"

namespace proreff::app {

namespace {

constexpr double kRadians = std::numbers::pi / 180.0;
constexpr float kMarkerRadius = 16.f;

double nowSeconds() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

Eigen::Vector3d directionOf(double yawDegrees, double pitchDegrees) {
    const double a = yawDegrees * kRadians, p = pitchDegrees * kRadians;
    return {std::cos(p) * std::cos(a), std::cos(p) * std::sin(a), std::sin(p)};
}

/// "I found it" pointing at the aimed pixel (button and F key).
void declareAim(Studio& studio, const HumanState& s) {
    const Eigen::Vector3d d = s.panorama.directionOf(s.aim->x(), s.aim->y());
    const double yaw = azimuthOf(d) / kRadians, pitch = pitchOf(d) / kRadians;
    act(studio, [&] { studio.human().found(studio, yaw, pitch); });
}

double wrap(double x, double period) {
    x = std::fmod(x, period);
    return x < 0 ? x + period : x;
}

/// The visible window of the panorama in the screen rectangle (origin, size), for the state's
/// yaw, pitch and zoom.
struct PanoramaWindow {
    double scale = 1;       ///< screen pixels per panorama pixel
    double x0 = 0, y0 = 0;  ///< panorama pixel at the window's top-left
    double spanX = 0, spanY = 0;
    ImVec2 topLeft;
    int width = 1, height = 1;

    ImVec2 toScreen(const Eigen::Vector2d& p, bool& visible) const {
        const double dx = wrap(p.x() - x0, width);
        visible = dx <= spanX && p.y() >= y0 && p.y() <= y0 + spanY;
        return ImVec2(topLeft.x + float(dx * scale), topLeft.y + float((p.y() - y0) * scale));
    }
    Eigen::Vector2d toPanorama(ImVec2 s) const {
        return {wrap(x0 + (s.x - topLeft.x) / scale, width), y0 + (s.y - topLeft.y) / scale};
    }
};

PanoramaWindow windowOf(HumanState& s, ImVec2 origin, ImVec2 size) {
    PanoramaWindow w;
    w.width = s.texture.width();
    w.height = s.texture.height();
    w.scale = s.zoom * double(size.y) / w.height;
    w.spanX = std::min<double>(w.width, size.x / w.scale);
    w.spanY = std::min<double>(w.height, size.y / w.scale);
    const Eigen::Vector2d c = s.panorama.pixelOf(directionOf(s.yaw, s.pitch));
    const double cy = std::clamp(c.y(), w.spanY / 2, w.height - w.spanY / 2);
    s.pitch = pitchOf(s.panorama.directionOf(c.x(), cy)) / kRadians;  // the centre actually shown
    w.x0 = wrap(c.x() - w.spanX / 2, w.width);
    w.y0 = cy - w.spanY / 2;
    w.topLeft = ImVec2(origin.x + float((size.x - w.spanX * w.scale) / 2), origin.y);
    return w;
}

void drawImage(const HumanState& s, const PanoramaWindow& w) {
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const auto id = reinterpret_cast<ImTextureID>(static_cast<intptr_t>(s.texture.id()));
    const float v0 = float(w.y0 / w.height), v1 = float((w.y0 + w.spanY) / w.height);
    const double first = std::min(w.spanX, w.width - w.x0);  // up to the seam, then wrap
    const float h = float(w.spanY * w.scale);
    dl->AddImage(id, w.topLeft, ImVec2(w.topLeft.x + float(first * w.scale), w.topLeft.y + h),
                 ImVec2(float(w.x0 / w.width), v0), ImVec2(float((w.x0 + first) / w.width), v1));
    if (first < w.spanX)
        dl->AddImage(id, ImVec2(w.topLeft.x + float(first * w.scale), w.topLeft.y),
                     ImVec2(w.topLeft.x + float(w.spanX * w.scale), w.topLeft.y + h), ImVec2(0, v0),
                     ImVec2(float((w.spanX - first) / w.width), v1));
}

/// Zooms by 1.15 a wheel notch, keeping the panorama pixel under `mouse` where it is (the view's
/// centre moves towards the cursor when zooming in), within zoom 1 to 4.
void zoomAt(HumanState& s, const PanoramaWindow& w, ImVec2 mouse, float notches) {
    const double zoom = std::clamp(s.zoom * std::pow(1.15, notches), 1.0, 4.0);
    if (zoom == s.zoom) return;
    const Eigen::Vector2d under = w.toPanorama(mouse);
    const double scale = w.scale * zoom / s.zoom;
    const double dx = mouse.x - (w.topLeft.x + w.spanX * w.scale / 2);
    const double dy = mouse.y - (w.topLeft.y + w.spanY * w.scale / 2);
    const PanoramaLayout& l = s.panorama.layout;
    const double y = std::clamp(under.y() - dy / scale, 0.0, double(w.height) - 1e-6);
    const Eigen::Vector3d d = s.panorama.directionOf(wrap(under.x() - dx / scale, w.width), y);
    s.zoom = zoom;
    s.yaw = azimuthOf(d) / kRadians;
    s.pitch = std::clamp(pitchOf(d) / kRadians, l.pitchMin / kRadians, l.pitchMax / kRadians);
}

void clickMove(Studio& studio, HumanState& s, int k) {
    if (!s.gate.accept(nowSeconds(), s.busy())) return;
    act(studio, [&] { studio.human().moveNeighbour(studio, k); });
}

void logLook(Studio& studio, HumanState& s) {
    if (s.busy()) return;  // the next look logs where the view is then
    act(studio, [&] { studio.human().look(studio, s.yaw, s.pitch); });
}

/// The panorama with its markers; handles dragging, zoom, marker clicks and the aim click.
void drawPanorama(Studio& studio, HumanState& s, ImVec2 size) {
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    ImGui::InvisibleButton("##panorama", size);
    const bool hovered = ImGui::IsItemHovered(), active = ImGui::IsItemActive();
    if (s.texture.id() == 0) return;
    PanoramaWindow w = windowOf(s, origin, size);
    drawImage(s, w);
    studio.addViewBox(
        "view: panorama",
        {w.topLeft.x, w.topLeft.y, float(w.spanX * w.scale), float(w.spanY * w.scale)},
        "panel: Human baseline");
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const ImVec2 mouse = ImGui::GetIO().MousePos;

    int overMarker = -1, leftOut = 0, rightOut = 0;
    std::vector<int> shown;  // visible neighbours, nearest first
    std::vector<Eigen::Vector2f> at;
    for (size_t k = 0; k < s.view.neighbours.size(); ++k) {
        bool visible = false;
        const Eigen::Vector2d pixel = s.panorama.pixelOf(s.view.neighbours[k].offset);
        const ImVec2 p = w.toScreen(pixel, visible);
        if (!visible) {  // behind: count it on the nearer side
            const double dx = wrap(pixel.x() - w.x0, w.width) - w.spanX;
            (dx < (w.width - w.spanX) / 2 ? rightOut : leftOut) += 1;
            continue;
        }
        shown.push_back(int(k));
        at.emplace_back(p.x, p.y);
    }
    std::vector<int> byDistance(shown.size());
    std::iota(byDistance.begin(), byDistance.end(), 0);
    std::stable_sort(byDistance.begin(), byDistance.end(), [&](int a, int b) {
        return s.view.neighbours[size_t(shown[size_t(a)])].metres <
               s.view.neighbours[size_t(shown[size_t(b)])].metres;
    });
    // Markers in one direction (a near and a far neighbour) stack upwards with a line to where
    // they lie, so none hides another or its label.
    const std::vector<Eigen::Vector2f> placed =
        spreadMarks(at, kMarkerRadius, ImGui::GetTextLineHeight(), byDistance);
    for (size_t m = 0; m < shown.size(); ++m) {
        const size_t k = size_t(shown[m]);
        const auto& n = s.view.neighbours[k];
        const ImVec2 p(placed[m].x(), placed[m].y());
        if (placed[m] != at[m]) {
            dl->AddLine(ImVec2(at[m].x(), at[m].y()), ImVec2(p.x, p.y + kMarkerRadius),
                        IM_COL32(255, 255, 255, 200), 1.5f);
            dl->AddCircleFilled(ImVec2(at[m].x(), at[m].y()), 3.f, IM_COL32(255, 255, 255, 220));
        }
        const float dx = mouse.x - p.x, dy = mouse.y - p.y;
        const bool over = hovered && dx * dx + dy * dy < kMarkerRadius * kMarkerRadius;
        if (over) overMarker = int(k);
        dl->AddCircleFilled(p, kMarkerRadius,
                            over ? IM_COL32(90, 255, 120, 220) : IM_COL32(40, 200, 90, 170));
        dl->AddCircle(p, kMarkerRadius, IM_COL32(255, 255, 255, 230), 0, 2.f);
        const std::string number = std::to_string(k + 1);
        dl->AddText(ImVec2(p.x - 4, p.y - 7), IM_COL32(255, 255, 255, 255), number.c_str());
        const std::string label = fmt::format("{:.1f} m", n.metres);
        dl->AddText(ImVec2(p.x - 14, p.y + kMarkerRadius + 2), IM_COL32(255, 255, 255, 255),
                    label.c_str());
    }
    const float midY = w.topLeft.y + float(w.spanY * w.scale / 2);
    const float right = w.topLeft.x + float(w.spanX * w.scale);
    if (leftOut > 0)
        dl->AddText(ImGui::GetFont(), 22.f, ImVec2(w.topLeft.x + 6, midY),
                    IM_COL32(90, 255, 120, 255), fmt::format("< {} more", leftOut).c_str());
    if (rightOut > 0)
        dl->AddText(ImGui::GetFont(), 22.f, ImVec2(right - 96, midY), IM_COL32(90, 255, 120, 255),
                    fmt::format("{} more >", rightOut).c_str());
    if (s.aim) {
        bool visible = false;
        const ImVec2 p = w.toScreen(*s.aim, visible);
        if (visible) {
            dl->AddCircle(p, 12, IM_COL32(255, 220, 40, 255), 0, 3.f);
            dl->AddLine(ImVec2(p.x - 18, p.y), ImVec2(p.x + 18, p.y), IM_COL32(255, 220, 40, 255),
                        2.f);
            dl->AddLine(ImVec2(p.x, p.y - 18), ImVec2(p.x, p.y + 18), IM_COL32(255, 220, 40, 255),
                        2.f);
        }
    }
    if (s.busy()) {
        dl->AddRectFilled(
            w.topLeft,
            ImVec2(w.topLeft.x + float(w.spanX * w.scale), w.topLeft.y + float(w.spanY * w.scale)),
            IM_COL32(0, 0, 0, 120));
        const std::string text = s.jobLabel + "...";
        dl->AddText(ImGui::GetFont(), 28.f,
                    ImVec2(origin.x + size.x / 2 - 60, origin.y + size.y / 2),
                    IM_COL32(255, 255, 255, 255), text.c_str());
    }

    // Drag: look around (logged when the drag ends); click: a marker walks, elsewhere aims.
    if (active && ImGui::IsMouseDragging(ImGuiMouseButton_Left, 3.f)) {
        const ImVec2 d = ImGui::GetIO().MouseDelta;
        s.yaw = std::remainder(s.yaw + d.x / w.scale * 360.0 / w.width, 360.0);
        const PanoramaLayout& l = s.panorama.layout;
        s.pitch += d.y / w.scale * (l.pitchMax - l.pitchMin) / kRadians / w.height;
        s.dragging = true;
    }
    if (ImGui::IsItemDeactivated()) {
        if (s.dragging) {
            s.dragging = false;
            logLook(studio, s);
        } else if (overMarker >= 0) {
            clickMove(studio, s, overMarker);
        } else if (!s.busy()) {
            s.aim = w.toPanorama(mouse);
        }
    }
    if (hovered && ImGui::GetIO().MouseWheel != 0) zoomAt(s, w, mouse, ImGui::GetIO().MouseWheel);
}

void drawActions(Studio& studio, HumanState& s) {
    HumanMode& mode = studio.human();
    const bool idle = !s.busy();
    ImGui::BeginDisabled(!idle || s.view.previous.empty());
    if (ImGui::Button("Back") && s.gate.accept(nowSeconds(), s.busy()))
        act(studio, [&] { mode.back(studio); });
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::BeginDisabled(!idle || !s.aim);
    if (ImGui::Button("I found it")) declareAim(studio, s);
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::TextDisabled(s.aim ? "(aimed: the cross)" : "(click on the object first)");
    // At the window's right edge, so it stays put whatever the hint says.
    const float giveUpWidth =
        ImGui::CalcTextSize("Give up").x + 2 * ImGui::GetStyle().FramePadding.x;
    const float hintEnd = ImGui::GetItemRectMax().x - ImGui::GetWindowPos().x;
    ImGui::SameLine(std::max(hintEnd + 60, ImGui::GetWindowContentRegionMax().x - giveUpWidth));
    ImGui::BeginDisabled(!idle);
    if (ImGui::Button("Give up")) ImGui::OpenPopup("Give up?");
    ImGui::EndDisabled();
    if (ImGui::BeginPopupModal("Give up?", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
        ImGui::Text("Give up looking for %s?", s.view.target.c_str());
        ImGui::TextDisabled("Enter: yes   Escape: no");
        if (ImGui::Button("Yes, give up") ||
            ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Enter), false)) {
            act(studio, [&] { mode.giveUp(studio); });
            ImGui::CloseCurrentPopup();
        }
        ImGui::SameLine();
        if (ImGui::Button("No, keep looking") ||
            ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape), false))
            ImGui::CloseCurrentPopup();
        ImGui::EndPopup();
    }

    // Keys (letters and digits are GLFW's key codes of those characters).
    if (!idle || ImGui::GetIO().WantTextInput || ImGui::IsPopupOpen("Give up?")) return;
    const auto pressed = [](int key) { return ImGui::IsKeyPressed(key, false); };
    double dyaw = 0, dpitch = 0;
    if (pressed(ImGui::GetKeyIndex(ImGuiKey_LeftArrow))) dyaw = 30;
    if (pressed(ImGui::GetKeyIndex(ImGuiKey_RightArrow))) dyaw = -30;
    if (pressed(ImGui::GetKeyIndex(ImGuiKey_UpArrow))) dpitch = 15;
    if (pressed(ImGui::GetKeyIndex(ImGuiKey_DownArrow))) dpitch = -15;
    if (dyaw != 0 || dpitch != 0) {
        s.yaw = std::remainder(s.yaw + dyaw, 360.0);
        s.pitch = std::clamp(s.pitch + dpitch, -60.0, 60.0);
        logLook(studio, s);
    }
    if (pressed('B') && !s.view.previous.empty() && s.gate.accept(nowSeconds(), false))
        act(studio, [&] { mode.back(studio); });
    if (pressed('F') && s.aim) declareAim(studio, s);
    if (pressed('G')) ImGui::OpenPopup("Give up?");
    for (int k = 0; k < std::min<int>(9, int(s.view.neighbours.size())); ++k)
        if (pressed('1' + k)) clickMove(studio, s, k);
}

/// "Begin the study: 3 challenges (Enter)", and why when fewer than --count are assigned.
std::string beginLabel(const HumanState& s) {
    std::string label =
        fmt::format("Begin the study: {} challenge{}", s.assigned, s.assigned == 1 ? "" : "s");
    if (s.assigned < size_t(s.options.count))
        label += fmt::format(" (one per building: the file has {} of the {} asked)", s.assigned,
                             s.options.count);
    return label + " (Enter)";
}

}  // namespace

void drawIdScreen(Studio& studio, HumanState& s) {
    ImGui::SetWindowFontScale(1.4f);
    ImGui::TextUnformatted("Human baseline: object search");
    ImGui::Separator();
    ImGui::TextUnformatted("Participant ID (letters, digits, - or _):");
    ImGui::SetNextItemWidth(260);
    if (!ImGui::IsAnyItemActive()) ImGui::SetKeyboardFocusHere();  // type at once
    const bool enter = ImGui::InputText("##id", s.idBuffer.data(), s.idBuffer.size(),
                                        ImGuiInputTextFlags_EnterReturnsTrue);
    ImGui::SameLine();
    if ((ImGui::Button("Start") || enter) && !s.busy())
        act(studio, [&] { studio.human().setParticipant(studio, s.idBuffer.data()); });
}

void drawInstructionScreen(Studio& studio, HumanState& s) {
    ImGui::SetWindowFontScale(1.4f);
    ImGui::Text("Welcome, %s.", s.participant.c_str());
    ImGui::Separator();
    ImGui::PushTextWrapPos(ImGui::GetContentRegionAvail().x);
    ImGui::TextUnformatted(humanInstructions());
    ImGui::PopTextWrapPos();
    ImGui::Spacing();
    if (!s.lastResult.empty() && s.practised) ImGui::TextDisabled("%s", s.lastResult.c_str());
    ImGui::Spacing();
    ImGui::BeginDisabled(s.busy());
    const auto key = [](int k) { return ImGui::IsKeyPressed(k, false); };
    if (ImGui::Button(s.practised ? "Practise again (P)" : "Practice challenge, not scored (P)") ||
        (!s.busy() && key('P')))
        act(studio, [&] { studio.human().practice(studio); });
    ImGui::SameLine(0, 40);
    if (ImGui::Button(beginLabel(s).c_str()) ||
        (!s.busy() && key(ImGui::GetKeyIndex(ImGuiKey_Enter))))
        act(studio, [&] { studio.human().beginStudy(studio); });
    ImGui::EndDisabled();
    if (s.busy()) ImGui::Text("%s...", s.jobLabel.c_str());
}

void drawChallengeScreen(Studio& studio, HumanState& s) {
    ImGui::SetWindowFontScale(1.5f);
    if (s.view.viewpoint.empty()) {
        ImGui::Text("%s...", s.busy() ? s.jobLabel.c_str() : "waiting");
        return;
    }
    if (s.view.practice)
        ImGui::TextUnformatted("Practice (not scored).  Find:");
    else
        ImGui::Text("Challenge %d of %d.  Find:", s.view.index + 1, s.view.total);
    ImGui::SameLine();
    ImGui::SetWindowFontScale(2.2f);  // the object's name, large, in the markers' yellow
    ImGui::TextColored(ImVec4(1.f, 0.86f, 0.16f, 1.f), "%s", s.view.target.c_str());
    ImGui::SetWindowFontScale(1.5f);
    ImGui::SameLine(0, 40);
    ImGui::TextDisabled("steps: %d", s.view.steps);
    // How the last challenge ended ("I found it": reached or not), until this one ends.
    if (const std::string last = lastChallengeLine(s); !last.empty()) {
        ImGui::SetWindowFontScale(1.1f);
        ImGui::TextColored(ImVec4(0.55f, 0.85f, 1.f, 1.f), "%s", last.c_str());
    }
    ImGui::SetWindowFontScale(1.1f);
    ImGui::TextDisabled(
        "Drag to look around, scroll to zoom; click a green circle to walk there; click on the "
        "object, then \"I found it\".");
    const ImVec2 avail = ImGui::GetContentRegionAvail();
    drawPanorama(studio, s, ImVec2(avail.x, std::max(64.f, avail.y - 44)));
    ImGui::SetWindowFontScale(1.3f);
    drawActions(studio, s);
}

void drawSummaryScreen(Studio&, HumanState& s) {
    ImGui::SetWindowFontScale(1.4f);
    ImGui::Text("Thank you, %s: all %zu challenges done.", s.participant.c_str(), s.summary.size());
    ImGui::Separator();
    for (const ParticipantSummary& r : summariseParticipants(s.summary))
        ImGui::Text(
            "Reached the object: %d of %d.  Declared found: %d (%d of them reached).  "
            "Mean SPL %.2f.  %.0f s and %.1f moves per challenge.",
            r.reached, r.challenges, r.declaredFound, r.declaredAndReached, r.spl, r.meanSeconds,
            r.meanMoves);
    if (ImGui::BeginTable("summary", 6, ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg)) {
        for (const char* h : {"#", "object", "reached", "declared", "moves", "seconds"})
            ImGui::TableSetupColumn(h);
        ImGui::TableHeadersRow();
        for (size_t k = 0; k < s.summary.size(); ++k) {
            const Episode& e = s.summary[k];
            ImGui::TableNextRow();
            ImGui::TableNextColumn();
            ImGui::Text("%zu", k + 1);
            ImGui::TableNextColumn();
            ImGui::TextUnformatted(e.target.c_str());
            ImGui::TableNextColumn();
            ImGui::TextUnformatted(e.success ? "yes" : "no");
            ImGui::TableNextColumn();
            ImGui::TextUnformatted(!e.human || e.human->declared.empty() ? "step limit"
                                   : e.human->declared == "found"        ? "I found it"
                                                                         : "gave up");
            ImGui::TableNextColumn();
            ImGui::Text("%d", e.human ? e.human->moves : e.steps);
            ImGui::TableNextColumn();
            ImGui::Text("%.0f", e.human ? e.human->seconds : 0.0);
        }
        ImGui::EndTable();
    }
}

}  // namespace proreff::app
