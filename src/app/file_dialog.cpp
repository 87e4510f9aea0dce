#include "app/file_dialog.hpp"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <filesystem>

namespace marionette::app {

namespace fs = std::filesystem;

namespace {
const std::vector<std::string> kModelExtensions = {".skel"};
const std::vector<std::string> kPoseExtensions = {".pose", ".txt"};
const std::vector<std::string> kImageExtensions = {".png", ".jpg", ".jpeg"};
const std::vector<std::string> kSceneExtensions = {".scene"};
}  // namespace

void FileDialog::open(FileDialogPurpose purpose, const std::string& initialPath) {
    purpose_ = purpose;
    path_ = initialPath;
    error_.clear();
    std::error_code ec;
    const fs::path p = initialPath.empty() ? fs::current_path(ec) : fs::path(initialPath);
    setDirectory(fs::is_directory(p, ec) ? p.string() : p.parent_path().string());
    open_ = true;
    justOpened_ = true;
}

void FileDialog::close() {
    open_ = false;
    error_.clear();
}

void FileDialog::setDirectory(const std::string& directory) { listing_ = listDirectory(directory, extensions()); }

const char* FileDialog::title() const {
    switch (purpose_) {
        case FileDialogPurpose::OpenModel: return "Open model";
        case FileDialogPurpose::LoadPose: return "Load pose";
        case FileDialogPurpose::SavePose: return "Save pose";
        case FileDialogPurpose::SaveBitmap: return "Save bitmap file";
        case FileDialogPurpose::AddModel: return "Add a model to the scene";
        case FileDialogPurpose::OpenScene: return "Open scene";
        case FileDialogPurpose::SaveScene: return "Save scene";
    }
    return "File";
}

const std::vector<std::string>& FileDialog::extensions() const {
    switch (purpose_) {
        case FileDialogPurpose::OpenModel:
        case FileDialogPurpose::AddModel: return kModelExtensions;
        case FileDialogPurpose::SaveBitmap: return kImageExtensions;
        case FileDialogPurpose::OpenScene:
        case FileDialogPurpose::SaveScene: return kSceneExtensions;
        default: return kPoseExtensions;
    }
}

std::optional<std::string> FileDialog::draw() {
    if (!open_ && !popupShown_) return std::nullopt;
    if (justOpened_) {
        ImGui::OpenPopup(title());
        justOpened_ = false;
    }
    std::optional<std::string> chosen;
    const ImVec2 center = ImGui::GetMainViewport()->GetCenter();
    ImGui::SetNextWindowPos(center, ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
    ImGui::SetNextWindowSize(ImVec2(560, 420), ImGuiCond_Appearing);
    bool keepOpen = true;
    popupShown_ = ImGui::BeginPopupModal(title(), &keepOpen);
    if (!popupShown_) {  // closed by its close button, or by ImGui opening another modal
        close();
        return std::nullopt;
    }
    if (!open_) {  // closed by the caller since the last frame
        ImGui::CloseCurrentPopup();
        ImGui::EndPopup();
        popupShown_ = false;
        return std::nullopt;
    }
    if (purpose_ == FileDialogPurpose::OpenModel || purpose_ == FileDialogPurpose::AddModel)
        ImGui::TextWrapped("A .skel file or a prefix P (reads P.skel, P.obj, P.attach), or a built-in name.");
    else if (purpose_ == FileDialogPurpose::SaveBitmap)
        ImGui::TextWrapped("The 3D view as PNG or JPEG, chosen by the extension (.png, .jpg).");
    else if (purpose_ == FileDialogPurpose::SaveScene)
        ImGui::TextWrapped("A .scene file; edited poses are saved beside it (NAME.INSTANCE.pose).");
    ImGui::TextDisabled("%s", listing_.directory.c_str());

    const float footer = ImGui::GetFrameHeightWithSpacing() * 2 + (error_.empty() ? 0 : ImGui::GetTextLineHeightWithSpacing() * 2);
    ImGui::BeginChild("entries", ImVec2(0, -footer), true);
    if (ImGui::Selectable("../", false, ImGuiSelectableFlags_AllowDoubleClick))
        setDirectory(fs::path(listing_.directory).parent_path().string());
    if (!listing_.error.empty()) ImGui::TextColored(ImVec4(1, 0.4f, 0.4f, 1), "%s", listing_.error.c_str());
    std::string enter;  // a directory clicked this frame; changing the listing mid-loop would invalidate it
    for (const auto& e : listing_.entries) {
        const std::string full = (fs::path(listing_.directory) / e.name).string();
        const std::string label = e.isDirectory ? e.name + "/" : e.name;
        if (ImGui::Selectable(label.c_str(), path_ == full, ImGuiSelectableFlags_AllowDoubleClick)) {
            if (e.isDirectory) {
                enter = full;
            } else {
                path_ = full;
                if (ImGui::IsMouseDoubleClicked(0)) chosen = path_;
            }
        }
    }
    if (!enter.empty()) setDirectory(enter);
    ImGui::EndChild();

    if (!error_.empty()) ImGui::TextColored(ImVec4(1, 0.4f, 0.4f, 1), "%s", error_.c_str());
    ImGui::SetNextItemWidth(-1);
    if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
    if (ImGui::InputText("##path", &path_, ImGuiInputTextFlags_EnterReturnsTrue)) chosen = path_;
    const bool saving = purpose_ == FileDialogPurpose::SavePose || purpose_ == FileDialogPurpose::SaveBitmap ||
                        purpose_ == FileDialogPurpose::SaveScene;
    if (ImGui::Button(saving ? "Save" : "Open", ImVec2(120, 0))) chosen = path_;
    ImGui::SameLine();
    if (ImGui::Button("Cancel", ImVec2(120, 0)) || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) {
        close();
        ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
    if (chosen) {
        std::error_code ec;
        if (fs::is_directory(*chosen, ec)) {  // Enter on a folder opens the folder
            setDirectory(*chosen);
            chosen.reset();
        } else {
            error_.clear();
        }
    }
    return chosen;
}

}  // namespace marionette::app
