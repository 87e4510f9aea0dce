// marionette: the command line. Each subcommand lives in its own *_command.cpp.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>

#include "cli/commands.hpp"
#include "core/error.hpp"

int main(int argc, char** argv) {
    CLI::App app{"Marionette: hierarchical character modeling and skinning (SSD).\n"
                 "Run with no subcommand to open the viewer on a MODEL (default: the built-in humanoid).",
                 "marionette"};
    app.set_version_flag("--version", "marionette 0.1.0");
    app.require_subcommand(0, 1);
    marionette::cli::addInfoCommand(app);
    marionette::cli::addPoseCommand(app);
    marionette::cli::addBenchCommand(app);
    marionette::cli::addWeightsCommand(app);
    marionette::cli::addCheckCommand(app);
#ifdef MARIONETTE_HAVE_RENDER
    marionette::cli::addRenderCommand(app);
#endif
#ifdef MARIONETTE_HAVE_VIEWER
    marionette::cli::addViewerCommands(app);
#endif
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e);
    } catch (const marionette::InputError& e) {
        std::fprintf(stderr, "%s\n", e.what());
        return 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "marionette: %s\n", e.what());
        return 1;
    }
    return 0;
}
