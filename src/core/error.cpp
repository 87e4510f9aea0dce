#include "core/error.hpp"

namespace marionette {

std::string InputError::format(const std::string& file, int line, const std::string& what) {
    std::string s;
    s.reserve(file.size() + what.size() + 16);
    s.append(file);
    if (line > 0) s.append(":").append(std::to_string(line));
    if (!s.empty()) s.append(": ");
    s.append(what);
    return s;
}

}  // namespace marionette
