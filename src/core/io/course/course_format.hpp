// The course's three-file characters: P.skel (skeleton), P.obj (rest mesh), P.attach
// (weights), as the assignment's `a2 data/Model1` reads them. MODEL may be the prefix P
// or any of the three file names; --skel, --mesh and --weights override the prefix's
// files. A .skel alone (`info --skel S`) is a skeleton-only character.
//
// The inverse bind matrices are the rest pose's (the format has none of its own).
#pragma once

#include "core/io/format_registry.hpp"

namespace marionette {

AssetFormat courseFormat();
// `convert IN PREFIX --format course`: PREFIX.skel, PREFIX.obj, PREFIX.attach (course_writer.hpp).
AssetWriter courseWriter();

}  // namespace marionette
