#include "app/studio/file_dialog.h"

#include <fmt/core.h>
#include <imgui.h>

#include <system_error>

#include "app/studio/studio.h"
#include "core/errors.h"

namespace proreff::app {
namespace fs = std::filesystem;

namespace {

std::string sizeText(uintmax_t bytes) {
    if (bytes < 1024) return fmt::format("{} B", bytes);
    if (bytes < (uintmax_t(1) << 20)) return fmt::format("{:.1f} KiB", double(bytes) / 1024);
    return fmt::format("{:.1f} MiB", double(bytes) / double(1 << 20));
}

}  // namespace

const char* openKindName(OpenKind kind) {
    switch (kind) {
        case OpenKind::Data:
            return "data folder";
        case OpenKind::Field:
            return "field";
        case OpenKind::BaseField:
            return "base field";
        case OpenKind::Runs:
            return "run folder";
    }
    return "";
}

void FileDialog::open(OpenKind kind, const fs::path& start) {
    kind_ = kind;
    open_ = focus_ = true;
    error_.clear();
    std::error_code ec;
    fs::path dir = start.empty() ? fs::current_path(ec) : fs::absolute(start, ec);
    if (!fs::is_directory(dir, ec)) dir = dir.parent_path();
    enter(dir);
}

void FileDialog::enter(const fs::path& folder) {
    try {
        entries_ = listDirectory(folder, picksFolders() ? std::vector<std::string>{}
                                                        : std::vector<std::string>{".safetensors"});
        folder_ = folder.lexically_normal();
        error_.clear();
    } catch (const DataError& e) {
        error_ = e.what();  // stay where we were
    }
    typed_ = folder_.string();
    selected_ = -1;
}

void FileDialog::choose(Studio& s, const fs::path& path) {
    try {
        switch (kind_) {
            case OpenKind::Data:
                s.openData(path);
                break;
            case OpenKind::Field:
                s.openField(path, false);
                break;
            case OpenKind::BaseField:
                s.openField(path, true);
                break;
            case OpenKind::Runs:
                s.openRuns(path);
                break;
        }
        open_ = false;
    } catch (const std::exception& e) {
        error_ = e.what();
    }
}

void FileDialog::draw(Studio& s) {
    if (!open_) return;
    const std::string title = fmt::format("Open a {}###open", openKindName(kind_));
    if (focus_) {
        ImGui::OpenPopup(title.c_str());
        focus_ = false;
    }
    ImGui::SetNextWindowSize(ImVec2(560, 420), ImGuiCond_Appearing);
    bool keep = true;
    if (!ImGui::BeginPopupModal(title.c_str(), &keep)) {
        open_ = keep && open_;
        return;
    }
    char buffer[1024] = {};
    typed_.copy(buffer, sizeof(buffer) - 1);
    if (ImGui::Button("Up")) enter(folder_.parent_path());
    ImGui::SameLine();
    ImGui::SetNextItemWidth(-1);
    if (ImGui::InputText("##path", buffer, sizeof(buffer), ImGuiInputTextFlags_EnterReturnsTrue))
        enter(fs::path(buffer));
    else
        typed_ = buffer;

    const float listHeight =
        ImGui::GetContentRegionAvail().y - 3 * ImGui::GetFrameHeightWithSpacing();
    ImGui::BeginChild("##entries", ImVec2(0, listHeight), true);
    fs::path enterNext, openNext;
    for (int i = 0; i < int(entries_.size()); ++i) {
        const DirectoryEntry& e = entries_[size_t(i)];
        const std::string label =
            e.directory ? e.name + "/" : e.name + "  (" + sizeText(e.bytes) + ")";
        if (ImGui::Selectable(label.c_str(), selected_ == i,
                              ImGuiSelectableFlags_AllowDoubleClick)) {
            selected_ = i;
            if (ImGui::IsMouseDoubleClicked(0))
                (e.directory ? enterNext : openNext) = folder_ / e.name;
        }
    }
    if (entries_.empty())
        ImGui::TextDisabled(picksFolders() ? "(no sub-folders or files)"
                                           : "(no .safetensors here)");
    ImGui::EndChild();
    if (!enterNext.empty()) enter(enterNext);

    const DirectoryEntry* chosen = selected_ >= 0 && size_t(selected_) < entries_.size()
                                       ? &entries_[size_t(selected_)]
                                       : nullptr;
    if (picksFolders()) {
        const fs::path target = chosen && chosen->directory ? folder_ / chosen->name : folder_;
        if (ImGui::Button(fmt::format("Open {}", target.filename().string()).c_str()))
            openNext = target;
    } else if (ImGui::Button("Open") && chosen && !chosen->directory) {
        openNext = folder_ / chosen->name;
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) open_ = false;
    if (!openNext.empty()) choose(s, openNext);
    if (!error_.empty()) ImGui::TextColored(ImVec4(1.f, 0.45f, 0.4f, 1.f), "%s", error_.c_str());
    if (!open_ || !keep) {
        open_ = false;
        ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
}

}  // namespace proreff::app
