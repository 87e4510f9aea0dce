// A small modal file browser in ImGui: a path field, the current directory's folders and
// matching files, OK and Cancel. The dialog only picks a path; the caller tries to use it
// and either closes the dialog or shows the error in it (the dialog stays open, so the user
// can fix the path). Saving over a file that exists asks first, inside the dialog: the path
// is returned only once the user chose Replace.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "app/directory_listing.hpp"

namespace marionette::app {
class UiProbe;
}

namespace marionette::app {

enum class FileDialogPurpose { OpenModel, LoadPose, SavePose, SaveBitmap, LoadKeys, SaveKeys, ApplyMotion };

class FileDialog {
public:
    void open(FileDialogPurpose purpose, const std::string& initialPath);
    void close();
    bool isOpen() const { return open_; }
    FileDialogPurpose purpose() const { return purpose_; }
    void showError(std::string message) { error_ = std::move(message); }

    // Call once a frame; returns the chosen path in the frame the user confirms it. The probe
    // (may be null) names the dialog's widgets for tests.
    std::optional<std::string> draw(UiProbe* probe = nullptr);
    // A file that exists is waiting for Replace or Cancel.
    bool askingToReplace() const { return !replacing_.empty(); }

private:
    void setDirectory(const std::string& directory);
    const char* title() const;
    const std::vector<std::string>& extensions() const;

    bool open_ = false;
    bool justOpened_ = false;
    bool popupShown_ = false;  // ImGui still has the popup open (it is closed from inside it)
    FileDialogPurpose purpose_ = FileDialogPurpose::OpenModel;
    bool saving() const {
        return purpose_ == FileDialogPurpose::SavePose || purpose_ == FileDialogPurpose::SaveBitmap ||
               purpose_ == FileDialogPurpose::SaveKeys;
    }

    std::string path_;  // what the field holds
    std::string replacing_;  // a chosen path that exists, until Replace or Cancel
    DirectoryListing listing_;
    std::string error_;
};

}  // namespace marionette::app
