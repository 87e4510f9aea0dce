// What the file dialog lists: a directory's subdirectories and the files a dialog cares
// about, sorted, without touching anything. Unreadable directories give an error, not a throw.
#pragma once

#include <string>
#include <vector>

namespace marionette::app {

struct DirectoryEntry {
    std::string name;  // file name only
    bool isDirectory = false;
};

struct DirectoryListing {
    std::string directory;              // absolute and normalized
    std::vector<DirectoryEntry> entries;  // directories first, then files; each group by name
    std::string error;                  // why the directory could not be read; entries empty then
};

// extensions: lower-case, with the dot (".skel"); empty lists every file. Hidden entries
// (names starting with '.') are left out.
DirectoryListing listDirectory(const std::string& directory, const std::vector<std::string>& extensions);

// True when the path's extension (case-insensitive) is one of `extensions` (or it is empty).
bool hasExtension(const std::string& path, const std::vector<std::string>& extensions);

}  // namespace marionette::app
