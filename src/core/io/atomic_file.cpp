#include "core/io/atomic_file.hpp"

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <sys/stat.h>
#include <unistd.h>

namespace marionette {

void writeFileAtomically(const std::string& path, const std::function<void(std::FILE*)>& write) {
    std::string tmpl = path + ".tmp.XXXXXX";
    const int fd = ::mkstemp(tmpl.data());
    if (fd < 0) throw std::runtime_error(path + ": cannot create file: " + std::strerror(errno));
    std::FILE* out = ::fdopen(fd, "wb");
    if (!out) {
        ::close(fd);
        ::unlink(tmpl.c_str());
        throw std::runtime_error(path + ": cannot create file: " + std::strerror(errno));
    }
    try {
        write(out);
    } catch (...) {
        std::fclose(out);
        ::unlink(tmpl.c_str());
        throw;
    }
    const bool failed = std::ferror(out) != 0;
    const int err = errno;
    if (std::fclose(out) != 0 || failed) {
        ::unlink(tmpl.c_str());
        throw std::runtime_error(path + ": write failed: " + std::strerror(failed ? err : errno));
    }
    // mkstemp makes the file 0600; give it the usual permissions a new file would get.
    const mode_t mask = ::umask(0);
    ::umask(mask);
    ::chmod(tmpl.c_str(), 0666 & ~mask);
    if (std::rename(tmpl.c_str(), path.c_str()) != 0) {
        const int renameErr = errno;
        ::unlink(tmpl.c_str());
        throw std::runtime_error(path + ": cannot write file: " + std::strerror(renameErr));
    }
}

void writeFileAtomically(const std::string& path, const std::string& content) {
    writeFileAtomically(path, [&](std::FILE* out) { std::fwrite(content.data(), 1, content.size(), out); });
}

}  // namespace marionette
