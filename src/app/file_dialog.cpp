#include "app/file_dialog.hpp"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <filesystem>
#include <string_view>

#include "core/io/format_registry.hpp"

#include "app/ui_probe.hpp"

#include "core/io/format_registry.hpp"

namespace marionette::app {

namespace fs = std::filesystem;

namespace {
// Every extension a reader in the format registry claims (.skel, .obj, .glb, .fbx, .dae, ...).
const std::vector<std::string>& modelExtensions() {
    static const std::vector<std::string> all = [] {
        std::vector<std::string> out;
        for (const AssetFormat& f : assetFormats()) out.insert(out.end(), f.extensions.begin(), f.extensions.end());
        return out;
    }();
    return all;
}
const std::vector<std::string> kPoseExtensions = {".pose", ".txt"};
const std::vector<std::string> kImageExtensions = {".png", ".jpg", ".jpeg"};
const std::vector<std::string> kKeysExtensions = {".keys"};
// Motion: every registered format but the course's (whose files hold no clips).
const std::vector<std::string>& motionExtensions() {
    static const std::vector<std::string> list = [] {
        std::vector<std::string> out;
        for (const AssetFormat& f : assetFormats())
            if (std::string_view(f.id) != "course") out.insert(out.end(), f.extensions.begin(), f.extensions.end());
        return out;
    }();
    return list;
}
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
    replacing_.clear();
}

void FileDialog::setDirectory(const std::string& directory) { listing_ = listDirectory(directory, extensions()); }

const char* FileDialog::title() const {
    switch (purpose_) {
        case FileDialogPurpose::OpenModel: return "Open model";
        case FileDialogPurpose::LoadPose: return "Load pose";
        case FileDialogPurpose::SavePose: return "Save pose";
        case FileDialogPurpose::SaveBitmap: return "Save bitmap file";
        case FileDialogPurpose::LoadKeys: return "Load keyframes";
        case FileDialogPurpose::SaveKeys: return "Save keyframes";
        case FileDialogPurpose::ApplyMotion: return "Apply motion";
    }
    return "File";
}

const std::vector<std::string>& FileDialog::extensions() const {
    switch (purpose_) {
        case FileDialogPurpose::OpenModel: return modelExtensions();
        case FileDialogPurpose::SaveBitmap: return kImageExtensions;
        case FileDialogPurpose::LoadKeys:
        case FileDialogPurpose::SaveKeys: return kKeysExtensions;
        case FileDialogPurpose::ApplyMotion: return motionExtensions();
        default: return kPoseExtensions;
    }
}

std::optional<std::string> FileDialog::draw(UiProbe* probe) {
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
    if (purpose_ == FileDialogPurpose::OpenModel)
        ImGui::TextWrapped("A .skel file or a prefix P (reads P.skel, P.obj, P.attach), a glTF, FBX or Collada file (.glb, .gltf, .fbx, .dae, ...), or a built-in name.");
    else if (purpose_ == FileDialogPurpose::SaveBitmap)
        ImGui::TextWrapped("The 3D view as PNG or JPEG, chosen by the extension (.png, .jpg).");
    else if (purpose_ == FileDialogPurpose::ApplyMotion)
        ImGui::TextWrapped("A file's first clip (BVH, glTF, .keys ...), retargeted onto the character by joint names.");
    ImGui::TextDisabled("%s", listing_.directory.c_str());

    // The footer holds the message (wrapped at word boundaries, however long), the path and
    // the buttons; the listing takes what is left.
    const float wrapWidth = ImGui::GetContentRegionAvail().x;
    const std::string& message = replacing_.empty() ? error_ : replacing_;
    const float messageHeight =
        message.empty() ? 0 : ImGui::CalcTextSize(message.c_str(), nullptr, false, wrapWidth).y + ImGui::GetStyle().ItemSpacing.y + 40;
    const float footer = ImGui::GetFrameHeightWithSpacing() * 2 + messageHeight;
    ImGui::BeginChild("entries", ImVec2(0, -footer), true);
    if (ImGui::Selectable("../", false, ImGuiSelectableFlags_AllowDoubleClick))
        setDirectory(fs::path(listing_.directory).parent_path().string());
    if (!listing_.error.empty()) ImGui::TextColored(ImVec4(1, 0.4f, 0.4f, 1), "%s", listing_.error.c_str());
    std::string enter;  // a directory clicked this frame; changing the listing mid-loop would invalidate it
    bool doubleClicked = false;
    for (const auto& e : listing_.entries) {
        const std::string full = (fs::path(listing_.directory) / e.name).string();
        const std::string label = e.isDirectory ? e.name + "/" : e.name;
        if (ImGui::Selectable(label.c_str(), path_ == full, ImGuiSelectableFlags_AllowDoubleClick)) {
            if (e.isDirectory) {
                enter = full;
            } else {
                path_ = full;
                doubleClicked = doubleClicked || ImGui::IsMouseDoubleClicked(0);
            }
        }
    }
    if (!enter.empty()) setDirectory(enter);
    ImGui::EndChild();

    if (!replacing_.empty() && path_ != replacing_) replacing_.clear();  // the user typed another name
    if (!replacing_.empty()) {
        // Saving over a file that exists: say so, and wait for an answer.
        ImGui::PushTextWrapPos(0.0f);
        ImGui::TextUnformatted((replacing_ + " exists. Replace it?").c_str());
        ImGui::PopTextWrapPos();
        if (probe) probe->item("dialog:replace-question");
        const bool replace = ImGui::Button("Replace", ImVec2(120, 0));
        if (probe) probe->item("button:replace");
        ImGui::SameLine();
        const bool keep = ImGui::Button("Keep it", ImVec2(120, 0));
        if (probe) probe->item("button:keep");
        if (replace) chosen = replacing_;
        if (replace || keep) replacing_.clear();
    } else if (!error_.empty()) {
        ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1, 0.4f, 0.4f, 1));
        ImGui::PushTextWrapPos(0.0f);
        ImGui::TextUnformatted(error_.c_str());
        ImGui::PopTextWrapPos();
        ImGui::PopStyleColor();
        if (probe) probe->item("dialog:error");
    }
    ImGui::SetNextItemWidth(-1);
    if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
    bool picked = ImGui::InputText("##path", &path_, ImGuiInputTextFlags_EnterReturnsTrue);
    if (probe) {
        probe->item("dialog:path");
        probe->state("dialog-path", path_);
    }
    picked |= ImGui::Button(saving() ? "Save" : "Open", ImVec2(120, 0));
    if (probe) probe->item("button:ok");
    picked |= doubleClicked;
    if (picked) {
        std::error_code ec;
        // A save over a file that exists waits for Replace; a folder is never "replaced".
        if (saving() && !fs::is_directory(path_, ec) && fs::exists(path_, ec)) replacing_ = path_;
        else chosen = path_;
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel", ImVec2(120, 0)) || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) {
        close();
        ImGui::CloseCurrentPopup();
    }
    if (probe) probe->state("dialog-window", std::to_string(int(ImGui::GetWindowPos().x)) + " " +
                                              std::to_string(int(ImGui::GetWindowPos().x + ImGui::GetWindowSize().x)));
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
