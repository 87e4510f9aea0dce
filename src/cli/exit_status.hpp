// The marionette command's exit statuses: one meaning each, documented in the README
// ("Exit status"), so that scripts can tell a typo from a bad file from a finding.
#pragma once

#include <CLI/CLI.hpp>
#include <stdexcept>
#include <string>

namespace marionette::cli {

constexpr int kExitOk = 0;
constexpr int kExitBadInput = 1;         // a file cannot be read or makes no sense; a model names nothing
constexpr int kExitCheckSerious = 2;     // `check` found something serious (since the first release)
constexpr int kExitUnreachable = 3;      // `ik`: a target out of reach (issue 12)
// The command line itself is wrong: an unknown option or subcommand, a missing or malformed
// value. 64 is EX_USAGE of BSD's sysexits.h; the small codes above are the commands' own.
constexpr int kExitUsage = 64;

// A usage error that a command finds itself, past CLI11's checks ("no such subcommand or
// model"): main prints `marionette: what` and exits with kExitUsage.
class UsageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// The subcommands the command line reached, each followed by a space ("bench skin "; "" for
// none), for the hint after a usage error.
std::string subcommandPath(const CLI::App& app);

}  // namespace marionette::cli
