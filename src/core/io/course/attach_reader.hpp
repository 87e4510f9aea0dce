// The course's .attach format: one line a vertex, in the mesh's vertex order, holding the
// weights of joints 1..J-1 (the root, joint 0, gets none). Trailing spaces, blank trailing
// lines and a missing final newline are fine. The result is raw: rows are not normalized
// (see normalizeRows) and negative weights are kept so `check` can report them.
#pragma once

#include <string>
#include <string_view>

#include "core/rig/skin_weights.hpp"

namespace marionette {

// skeletonSource and meshSource name the files the counts come from, so that weights paired
// with another character's skeleton or mesh say which files disagree (empty: "the skeleton",
// "the mesh").
SkinWeights parseAttach(std::string_view text, const std::string& source, int jointCount, int vertexCount,
                        const std::string& skeletonSource = {}, const std::string& meshSource = {});
SkinWeights readAttach(const std::string& path, int jointCount, int vertexCount, const std::string& skeletonSource = {},
                       const std::string& meshSource = {});

// Writes weights in the same format, with enough digits to read back the same floats.
void writeAttach(const std::string& path, const SkinWeights& weights, int jointCount);

}  // namespace marionette
