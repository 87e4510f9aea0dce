// FBX, Collada and Assimp's other formats in the format registry (reader only).
#pragma once

#include "core/io/format_registry.hpp"

namespace marionette {

AssetFormat assimpFormat();

}  // namespace marionette
