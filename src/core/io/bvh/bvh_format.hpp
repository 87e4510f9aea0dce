// BVH files in the format registry: an Asset with a skeleton-only character (bvh_reader.hpp)
// and its clip, which `view` and `render` show as a stick figure.
#pragma once

#include "core/io/format_registry.hpp"

namespace marionette {

AssetFormat bvhFormat();

}  // namespace marionette
