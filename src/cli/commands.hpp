// Every subcommand registers itself on the top-level app; each lives in its own file.
// A command's run function throws on failure; main turns that into a message and exit 1.
#pragma once

#include <CLI/CLI.hpp>

namespace marionette::cli {

void addInfoCommand(CLI::App& app);
void addPoseCommand(CLI::App& app);
void addBenchCommand(CLI::App& app);  // `bench skin`, `bench load` (bench_command.cpp)
void addWeightsCommand(CLI::App& app);
void addCheckCommand(CLI::App& app);

#ifdef MARIONETTE_HAVE_RENDER
// `render`: a picture of a posed character, offscreen (render_command.cpp).
void addRenderCommand(CLI::App& app);
#endif

#ifdef MARIONETTE_HAVE_VIEWER
// `view` and the bare `marionette [MODEL]` form (view_command.cpp).
void addViewerCommands(CLI::App& app);
#endif

}  // namespace marionette::cli
