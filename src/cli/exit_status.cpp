#include "cli/exit_status.hpp"

namespace marionette::cli {

std::string subcommandPath(const CLI::App& app) {
    std::string path;
    for (const CLI::App* at = &app;;) {
        const auto parsed = at->get_subcommands();
        if (parsed.empty()) return path;
        at = parsed.front();
        path += at->get_name() + " ";
    }
}

}  // namespace marionette::cli
