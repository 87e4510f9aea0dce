// A small modal file browser in ImGui: a path field, the current directory's folders and
// matching files, OK and Cancel. The dialog only picks a path; the caller tries to use it
// and either closes the dialog or shows the error in it (the dialog stays open, so the user
// can fix the path).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "app/directory_listing.hpp"

namespace marionette::app {

enum class FileDialogPurpose { OpenModel, LoadPose, SavePose, SaveBitmap, AddModel, OpenScene, SaveScene };

class FileDialog {
public:
    void open(FileDialogPurpose purpose, const std::string& initialPath);
    void close();
    bool isOpen() const { return open_; }
    FileDialogPurpose purpose() const { return purpose_; }
    void showError(std::string message) { error_ = std::move(message); }

    // Call once a frame; returns the chosen path in the frame the user confirms it.
    std::optional<std::string> draw();

private:
    void setDirectory(const std::string& directory);
    const char* title() const;
    const std::vector<std::string>& extensions() const;

    bool open_ = false;
    bool justOpened_ = false;
    bool popupShown_ = false;  // ImGui still has the popup open (it is closed from inside it)
    FileDialogPurpose purpose_ = FileDialogPurpose::OpenModel;
    std::string path_;  // what the field holds
    DirectoryListing listing_;
    std::string error_;
};

}  // namespace marionette::app
