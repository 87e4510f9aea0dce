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
    // On disk before the rename: otherwise a crash soon after could leave the new name
    // pointing at an empty file, and the old content gone.
    const bool failed = std::fflush(out) != 0 || std::ferror(out) != 0 || ::fsync(::fileno(out)) != 0;
    const int err = errno;
    if (std::fclose(out) != 0 || failed) {
        ::unlink(tmpl.c_str());
        throw std::runtime_error(path + ": write failed: " + std::strerror(failed ? err : errno));
    }
    // mkstemp makes the file 0600. Replacing a file keeps its permissions; a new file gets
    // the usual ones (0666 less the umask).
    struct stat existing {};
    if (::stat(path.c_str(), &existing) == 0 && S_ISREG(existing.st_mode)) {
        ::chmod(tmpl.c_str(), existing.st_mode & 07777);
    } else {
        const mode_t mask = ::umask(0);
        ::umask(mask);
        ::chmod(tmpl.c_str(), 0666 & ~mask);
    }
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
