#include "app/studio/human_mode.h"

#include <fmt/core.h>
#include <imgui.h>

#include <array>
#include <optional>

#include "app/studio/panels.h"
#include "app/studio/studio.h"
#include "app/studio/studio_script.h"
#include "core/errors.h"
#include "core/matterport/images.h"
#include "core/search/challenge_check.h"
#include "core/search/challenge_io.h"
#include "core/search/human_study.h"
#include "renderer/image_texture.h"

namespace proreff::app {

struct HumanMode::State {
    StudioOptions options;
    ChallengeSet challenges;
    std::unique_ptr<HumanStudy> study;
    std::array<char, 65> idBuffer{};
    int yaw = 0, elevation = 1;  ///< camera index 0..2 (Matterport's three tilts), yaw 0..5
    ImageTexture texture;
    std::string shown;  ///< "<viewpoint>/<camera>/<yaw>" of the uploaded image
    std::string imageProblem;
    std::string lastResult;
};

HumanMode::HumanMode(const StudioOptions& options) : s_(std::make_unique<State>()) {
    s_->options = options;
    s_->challenges = readChallenges(options.challenges);
    // The whole file against the world before the first challenge is played.
    if (!options.data.empty()) checkChallenges(options.data, s_->challenges);
}

HumanMode::~HumanMode() = default;

HumanMode& humanMode(Studio& studio) {
    auto* mode = dynamic_cast<HumanMode*>(&studio.mode());
    if (!mode) throw UsageError("not in the human mode (proreff view --human)");
    return *mode;
}

void HumanMode::report(Studio& studio) {
    HumanStudy& st = *s_->study;
    if (st.finished()) {
        studio.notify(fmt::format("session {} finished ({} challenges)",
                                  st.session().path().string(), st.total()));
        return;
    }
    studio.notify(fmt::format("challenge {}/{} ({}): find a {}; at {}, {} steps", st.index() + 1,
                              st.total(), st.challenge()->id, st.challenge()->target,
                              st.viewpoint(), st.steps()));
}

void HumanMode::setParticipant(Studio& studio, const std::string& id) {
    if (s_->study) throw UsageError("a session is open already");
    HumanStudyOptions o;
    o.data = s_->options.data;
    o.sessions = s_->options.sessions;
    o.participant = id;
    o.count = s_->options.count;
    o.seed = s_->options.seed;
    s_->study = std::make_unique<HumanStudy>(s_->challenges, o);
    if (!s_->study->session().repairedProblem().empty())
        studio.notify(fmt::format("{}: {}: a partial last action was cut off; resuming",
                                  s_->study->session().path().string(),
                                  s_->study->session().repairedProblem()));
    report(studio);
}

namespace {

std::string endedLine(const HumanStudy& st, size_t before) {
    if (st.ended().size() <= before) return "";
    const Episode& e = st.ended().back();
    return fmt::format("{}: {} ({}, {} steps)", e.challenge, e.success ? "found" : "not found",
                       e.stopReason, e.steps);
}

}  // namespace

void HumanMode::moveTo(Studio& studio, const std::string& viewpoint) {
    if (!s_->study) throw UsageError("enter a participant ID first");
    const size_t before = s_->study->ended().size();
    s_->study->moveTo(viewpoint);
    if (const std::string l = endedLine(*s_->study, before); !l.empty()) {
        s_->lastResult = l;
        studio.notify(l);
    }
    report(studio);
}

void HumanMode::moveNeighbour(Studio& studio, int k) {
    if (!s_->study) throw UsageError("enter a participant ID first");
    const size_t before = s_->study->ended().size();
    s_->study->moveNeighbour(k);
    if (const std::string l = endedLine(*s_->study, before); !l.empty()) {
        s_->lastResult = l;
        studio.notify(l);
    }
    report(studio);
}

void HumanMode::giveUp(Studio& studio) {
    if (!s_->study) throw UsageError("enter a participant ID first");
    const size_t before = s_->study->ended().size();
    s_->study->giveUp();
    if (const std::string l = endedLine(*s_->study, before); !l.empty()) {
        s_->lastResult = l;
        studio.notify(l);
    }
    report(studio);
}

void HumanMode::look(int yaw, int elevation) {
    s_->yaw = ((s_->yaw + yaw) % 6 + 6) % 6;
    s_->elevation = std::clamp(s_->elevation + elevation, 0, 2);
}

void HumanMode::drawPanels(Studio& studio) {
    const ImGuiIO& io = ImGui::GetIO();
    ImGui::SetNextWindowPos(ImVec2(0, 0));
    ImGui::SetNextWindowSize(ImVec2(io.DisplaySize.x, io.DisplaySize.y - 24));
    ImGui::Begin("Human baseline", nullptr,
                 ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                     ImGuiWindowFlags_NoBringToFrontOnFocus);
    if (!s_->study) {
        ImGui::TextUnformatted("Participant ID:");
        ImGui::InputText("##id", s_->idBuffer.data(), s_->idBuffer.size());
        ImGui::SameLine();
        if (ImGui::Button("start"))
            act(studio, [&] { setParticipant(studio, std::string(s_->idBuffer.data())); });
        ImGui::End();
        return;
    }
    HumanStudy& st = *s_->study;
    if (st.finished()) {
        ImGui::Text("Thank you: all %d challenges done.", st.total());
        if (!s_->lastResult.empty()) ImGui::TextUnformatted(s_->lastResult.c_str());
        ImGui::End();
        return;
    }
    ImGui::Text("Challenge %d of %d.  Find: %s", st.index() + 1, st.total(),
                st.challenge()->target.c_str());
    ImGui::Text("Steps: %d   View: yaw %d/6, elevation %d/3 (drag or arrow keys)", st.steps(),
                s_->yaw + 1, s_->elevation + 1);
    if (!s_->lastResult.empty()) ImGui::TextDisabled("last: %s", s_->lastResult.c_str());

    const std::string key = fmt::format("{}/{}/{}", st.viewpoint(), s_->elevation, s_->yaw);
    if (key != s_->shown) {
        s_->shown = key;
        s_->imageProblem.clear();
        try {
            const cv::Mat rgb = readColorImage(colorImagePath(
                s_->options.data, st.challenge()->scan, st.viewpoint(), s_->elevation, s_->yaw));
            const cv::Mat packed = rgb.isContinuous() ? rgb : rgb.clone();
            s_->texture.upload(packed.cols, packed.rows, packed.data);
        } catch (const std::exception& e) {
            s_->imageProblem = e.what();
        }
    }
    const float panelH = 80.f;
    const ImVec2 avail = ImGui::GetContentRegionAvail();
    if (s_->imageProblem.empty() && s_->texture.id() != 0) {
        const float aspect = float(s_->texture.width()) / float(s_->texture.height());
        float h = std::max(32.f, avail.y - panelH), w = h * aspect;
        if (w > avail.x) {
            w = avail.x;
            h = w / aspect;
        }
        ImGui::Image(reinterpret_cast<ImTextureID>(static_cast<intptr_t>(s_->texture.id())),
                     ImVec2(w, h));
        if (ImGui::IsItemHovered() && ImGui::IsMouseDragging(ImGuiMouseButton_Left, 40.f)) {
            const ImVec2 d = ImGui::GetMouseDragDelta(ImGuiMouseButton_Left, 40.f);
            if (std::abs(d.x) >= std::abs(d.y))
                look(d.x > 0 ? -1 : 1, 0);
            else
                look(0, d.y > 0 ? 1 : -1);
            ImGui::ResetMouseDragDelta(ImGuiMouseButton_Left);
        }
    } else {
        ImGui::TextColored(ImVec4(1, 0.5f, 0.4f, 1), "%s", s_->imageProblem.c_str());
    }
    if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_LeftArrow))) look(-1, 0);
    if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_RightArrow))) look(1, 0);
    if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_UpArrow))) look(0, 1);
    if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_DownArrow))) look(0, -1);

    ImGui::TextUnformatted("Go to:");
    const NavGraph& g = st.world().graph();
    const int here = g.nodeOf(st.viewpoint());
    const std::vector<std::string> n = st.neighbours();
    for (size_t k = 0; k < n.size(); ++k) {
        ImGui::SameLine();
        const double metres = g.distance(here, g.nodeOf(n[k]));
        if (ImGui::Button(fmt::format("viewpoint {} ({:.1f} m)##{}", k + 1, metres, k).c_str()))
            act(studio, [&, k] { moveNeighbour(studio, int(k)); });
    }
    if (ImGui::Button("give up")) act(studio, [&] { giveUp(studio); });
    ImGui::End();
}

void HumanMode::drawViewport(Studio&, int, const Viewport&) {}  // no map, no scene

namespace {

using Args = std::vector<std::string>;

[[maybe_unused]] const bool registered = [] {
    ActionRegistry& r = studioActions();
    r.add("participant", 1, 1, "ID (human mode: open or resume that session)",
          [](Studio& s, const Args& a) { humanMode(s).setParticipant(s, a[0]); });
    r.add("move-to", 1, 1, "VIEWPOINT (human mode)",
          [](Studio& s, const Args& a) { humanMode(s).moveTo(s, a[0]); });
    r.add(
        "move-neighbour", 1, 1, "K (human mode: the K-th neighbour, 0-based)",
        [](Studio& s, const Args& a) { humanMode(s).moveNeighbour(s, int(scriptInteger(a[0]))); });
    r.add("give-up", 0, 0, "(human mode)", [](Studio& s, const Args&) { humanMode(s).giveUp(s); });
    r.add("look", 2, 2, "YAW ELEVATION (human mode: steps to turn)", [](Studio& s, const Args& a) {
        humanMode(s).look(int(scriptInteger(a[0], -1000, 1000)),
                          int(scriptInteger(a[1], -1000, 1000)));
    });
    return true;
}();

}  // namespace

}  // namespace proreff::app
