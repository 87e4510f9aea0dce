// What every fuzz target shares.
//
// An input is either accepted, and then what the reader built must be consistent, or
// rejected with an InputError that names the fuzzed source and a line inside the text.
// Anything else is a finding: another exception (libFuzzer reports it as uncaught), a
// sanitizer report, a hang, too much memory, or a broken invariant (require aborts).
//
// The targets are plain functions (LLVMFuzzerTestOneInput) so the same code runs under
// libFuzzer (fuzz/, `make fuzz`) and, through tests/fuzz/replay_main.cpp, over the
// regression corpus in every normal `make test`.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "core/error.hpp"

namespace marionette::fuzz {

// Aborts with a message when `ok` is false. Not assert(): the fuzz build is optimized.
inline void require(bool ok, const char* what) {
    if (ok) return;
    std::fprintf(stderr, "fuzz invariant broken: %s\n", what);
    std::abort();
}

// Lines as TextScanner counts them: a last line without a newline still counts.
inline int countLines(std::string_view text) {
    int lines = 0;
    for (char c : text) lines += c == '\n';
    if (!text.empty() && text.back() != '\n') ++lines;
    return lines;
}

// Runs parse(); a rejection is fine when it points into the text and says something.
template <class Parse>
void acceptOrReject(std::string_view text, const std::string& source, Parse&& parse) {
    try {
        parse();
    } catch (const InputError& e) {
        require(e.file() == source, "the error names another file");
        require(e.line() >= 0 && e.line() <= countLines(text), "the error's line is outside the text");
        require(std::string_view(e.what()).size() > source.size() + 2, "the error says nothing");
    }
}

inline std::string_view asText(const unsigned char* data, std::size_t size) {
    return {reinterpret_cast<const char*>(data), size};
}

}  // namespace marionette::fuzz
