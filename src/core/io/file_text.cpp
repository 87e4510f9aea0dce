#include "core/io/file_text.hpp"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include "core/io/text_scanner.hpp"

namespace marionette {

FileText::FileText(const std::string& path) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    struct stat st {};
    if (fd >= 0 && ::fstat(fd, &st) == 0 && S_ISREG(st.st_mode) && st.st_size > 0) {
        void* m = ::mmap(nullptr, static_cast<std::size_t>(st.st_size), PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0);
        if (m != MAP_FAILED) {
            mapping_ = m;
            size_ = static_cast<std::size_t>(st.st_size);
        }
    }
    if (fd >= 0) ::close(fd);
    if (!mapping_) copy_ = readTextFile(path);  // and its errors: cannot open, a directory, ...
}

FileText::~FileText() {
    if (mapping_) ::munmap(mapping_, size_);
}

}  // namespace marionette
