// marionette: the command line. Each subcommand lives in its own *_command.cpp.
#include <CLI/CLI.hpp>
#include <malloc.h>

#include <cstdio>
#include <exception>

#include "cli/commands.hpp"
#include "cli/exit_status.hpp"

int main(int argc, char** argv) {
    // Meshes, weights and skinned vertices are large buffers made and freed again on every
    // load and every pose. By default glibc hands each one back to the kernel when it is
    // freed (above 128 kB), so the next one page-faults in afresh: on Model1 that is a
    // quarter of a load's time. Keeping up to 64 MB of them mapped avoids it.
    mallopt(M_MMAP_THRESHOLD, 32 << 20);
    mallopt(M_TRIM_THRESHOLD, 64 << 20);
    CLI::App app{"Marionette: hierarchical character modeling and skinning (SSD).\n"
                 "Run with no subcommand to open the viewer on a MODEL (default: the built-in humanoid).",
                 "marionette"};
    app.set_version_flag("--version", "marionette 0.1.0");
    app.require_subcommand(0, 1);
    for (const auto& command : marionette::cli::subcommands()) command.add(app);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        // --help and --version end the parse with status 0; a command's own status (check's 2)
        // comes as a RuntimeError with nothing to print.
        if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) return app.exit(e);
        if (e.get_name() == "RuntimeError") return e.get_exit_code();
        std::fprintf(stderr, "marionette: %s\nRun 'marionette %s--help' for the options.\n", e.what(),
                     marionette::cli::subcommandPath(app).c_str());
        return marionette::cli::kExitUsage;
    } catch (const marionette::cli::UsageError& e) {
        std::fprintf(stderr, "marionette: %s\n", e.what());
        return marionette::cli::kExitUsage;
    } catch (const std::exception& e) {
        // Bad input: InputError's `file:line: what`, and every other failure of a command.
        std::fprintf(stderr, "marionette: %s\n", e.what());
        return marionette::cli::kExitBadInput;
    }
    return marionette::cli::kExitOk;
}
