// The viewer's tools, made fresh: one of each, in the order their panel sections, menu items
// and keys appear. tool_list.cpp holds the list.
#pragma once

#include <memory>
#include <vector>

#include "app/tools/tool.hpp"

namespace marionette::app {

std::vector<std::unique_ptr<Tool>> makeTools();

}  // namespace marionette::app
