#include "app/directory_listing.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <system_error>

namespace marionette::app {

namespace fs = std::filesystem;

bool hasExtension(const std::string& path, const std::vector<std::string>& extensions) {
    if (extensions.empty()) return true;
    std::string ext = fs::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    return std::find(extensions.begin(), extensions.end(), ext) != extensions.end();
}

DirectoryListing listDirectory(const std::string& directory, const std::vector<std::string>& extensions) {
    DirectoryListing out;
    std::error_code ec;
    const fs::path dir = fs::weakly_canonical(fs::absolute(directory.empty() ? "." : directory, ec), ec);
    out.directory = dir.string();
    fs::directory_iterator it(dir, fs::directory_options::skip_permission_denied, ec);
    if (ec) {
        out.error = out.directory + ": " + ec.message();
        return out;
    }
    for (; it != fs::directory_iterator(); it.increment(ec)) {
        if (ec) break;
        const std::string name = it->path().filename().string();
        if (name.empty() || name[0] == '.') continue;
        std::error_code typeError;
        const bool isDir = it->is_directory(typeError);
        if (!isDir && !hasExtension(name, extensions)) continue;
        out.entries.push_back({name, isDir});
    }
    std::sort(out.entries.begin(), out.entries.end(), [](const DirectoryEntry& a, const DirectoryEntry& b) {
        if (a.isDirectory != b.isDirectory) return a.isDirectory;
        return a.name < b.name;
    });
    return out;
}

}  // namespace marionette::app
