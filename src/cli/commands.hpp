// The subcommands, as a table (commands.cpp): each lives in its own *_command.cpp and
// registers itself on the top-level app. A command's run function throws on failure;
// main turns that into a message and an exit status.
#pragma once

#include <CLI/CLI.hpp>
#include <span>

namespace marionette::cli {

struct Subcommand {
    const char* name;
    void (*add)(CLI::App& app);
};

// In the order --help lists them.
std::span<const Subcommand> subcommands();

void addInfoCommand(CLI::App& app);
void addPoseCommand(CLI::App& app);
void addJointsCommand(CLI::App& app);
void addRetargetCommand(CLI::App& app);  // a clip onto another skeleton (retarget_command.cpp)
void addIkCommand(CLI::App& app);     // inverse kinematics to a pose file (ik_command.cpp)
void addBenchCommand(CLI::App& app);  // `bench skin`, `bench load` (bench_command.cpp)
void addWeightsCommand(CLI::App& app);
void addCheckCommand(CLI::App& app);
void addMetricsCommand(CLI::App& app);  // artifact metrics per method (metrics_command.cpp)
void addSweepCommand(CLI::App& app);    // range-of-motion sweep plots (sweep_command.cpp)
void addMeshIkCommand(CLI::App& app);  // mesh-based IK (meshik_command.cpp)
void addConvertCommand(CLI::App& app);  // `convert IN OUT` (convert_command.cpp)
#ifdef MARIONETTE_HAVE_RENDER
void addRenderCommand(CLI::App& app);  // a picture, offscreen (render_command.cpp)
#endif
#ifdef MARIONETTE_HAVE_VIEWER
void addViewerCommands(CLI::App& app);  // `view` and the bare `marionette [MODEL]` (view_command.cpp)
#endif

}  // namespace marionette::cli
