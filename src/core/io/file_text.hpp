// A text file's bytes for a reader that parses them once: a regular file is mapped (its
// pages populated up front), anything else (a pipe, a directory, a missing file) goes
// through readTextFile, which also words every error. For the big course files this saves
// what readTextFile's copy costs: zero-filling a buffer as large as the file, page faults
// on it, and the kernel's copy into it (together about a fifth of loading Model1).
#pragma once

#include <string>
#include <string_view>

namespace marionette {

class FileText {
public:
    explicit FileText(const std::string& path);
    ~FileText();
    FileText(const FileText&) = delete;
    FileText& operator=(const FileText&) = delete;

    std::string_view text() const { return mapping_ ? std::string_view(static_cast<const char*>(mapping_), size_) : copy_; }

private:
    void* mapping_ = nullptr;
    std::size_t size_ = 0;
    std::string copy_;
};

}  // namespace marionette
