// The table of subcommands. A new command: one *_command.cpp and one line here.
#include "cli/commands.hpp"

namespace marionette::cli {

namespace {
const Subcommand kSubcommands[] = {
    {"info", addInfoCommand},
    {"pose", addPoseCommand},
    {"joints", addJointsCommand},
    {"retarget", addRetargetCommand},
    {"ik", addIkCommand},
#ifdef MARIONETTE_HAVE_RENDER
    {"render", addRenderCommand},
#endif
    {"weights", addWeightsCommand},
    {"check", addCheckCommand},
    {"convert", addConvertCommand},
    {"bench", addBenchCommand},
    {"metrics", addMetricsCommand},
    {"sweep", addSweepCommand},
    {"meshik", addMeshIkCommand},
#ifdef MARIONETTE_HAVE_VIEWER
    {"view", addViewerCommands},
#endif
};
}  // namespace

std::span<const Subcommand> subcommands() { return kSubcommands; }

}  // namespace marionette::cli
