// Writing files so that nothing is ever half-written: the content goes to a temporary file
// beside the target, which is renamed over the target only when everything succeeded.
#pragma once

#include <cstdio>
#include <functional>
#include <string>

namespace marionette {

// Calls write(tmp) and renames tmp to `path`. Throws std::runtime_error (naming `path`)
// when the file cannot be created or written; the target is untouched then, and the
// temporary file is removed. Exceptions from `write` propagate the same way.
void writeFileAtomically(const std::string& path, const std::function<void(std::FILE*)>& write);
void writeFileAtomically(const std::string& path, const std::string& content);

}  // namespace marionette
