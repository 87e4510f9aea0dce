#include "app/tools/tool_list.hpp"

namespace marionette::app {

// A new tool is its file in tools/ plus one line in tool_list.def.
#define MARIONETTE_TOOL(make) std::unique_ptr<Tool> make();
#include "app/tools/tool_list.def"
#undef MARIONETTE_TOOL

std::vector<std::unique_ptr<Tool>> makeTools() {
    std::vector<std::unique_ptr<Tool>> tools;
#define MARIONETTE_TOOL(make) tools.push_back(make());
#include "app/tools/tool_list.def"
#undef MARIONETTE_TOOL
    return tools;
}

}  // namespace marionette::app
