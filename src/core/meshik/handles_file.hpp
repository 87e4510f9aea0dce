// The text files of `marionette meshik`:
//
//   handles (H.txt): one handle a line, `VERTEX X Y Z`: a 0-based vertex index and where
//                    that vertex must go. `#` comments and blank lines are allowed.
//   freeze  (F.txt): vertex indices (0-based) to hold where they are, any number a line,
//                    separated by spaces or tabs. `#` comments and blank lines are allowed.
//
// Errors name the file and line: a line that is not `VERTEX X Y Z`, an index that is not
// an integer or not a vertex of the mesh, a vertex given two handles, non-finite numbers,
// a handles file with no handle.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/math.hpp"

namespace marionette::meshik {

struct HandleLine {
    int vertex = 0;
    Vec3 target = Vec3::Zero();
    int line = 0;  // where it was read, for later messages
};

struct VertexLine {
    int vertex = 0;
    int line = 0;
};

std::vector<HandleLine> parseHandles(std::string_view text, const std::string& source, int vertexCount);
std::vector<HandleLine> readHandles(const std::string& path, int vertexCount);

// In file order, duplicates kept (each with its own line).
std::vector<VertexLine> parseVertexList(std::string_view text, const std::string& source, int vertexCount);
std::vector<VertexLine> readVertexList(const std::string& path, int vertexCount);

// A handles file that parseHandles reads back as the same handles (shortest exact numbers).
std::string formatHandles(const std::vector<HandleLine>& handles);

}  // namespace marionette::meshik
