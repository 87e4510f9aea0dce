// Fuzzes the freeze file of `marionette meshik` (parseVertexList: vertex indices, any number
// a line), then checks what it accepted: every index a vertex of the mesh, on a line inside
// the text, in file order.
#include <climits>
#include <cstddef>
#include <cstdint>

#include "core/meshik/handles_file.hpp"
#include "fuzz_counts.hpp"
#include "fuzz_support.hpp"

using namespace marionette;
using marionette::fuzz::require;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text = fuzz::asText(data, size);
    static const int counts[] = {13336, 100, 1, INT_MAX};
    const int vertexCount = counts[fuzz::nudgeOf(size)];
    fuzz::acceptOrReject(text, "fuzz-freeze.txt", [&] {
        const auto vertices = meshik::parseVertexList(text, "fuzz-freeze.txt", vertexCount);
        const int lines = fuzz::countLines(text);
        int lastLine = 0;
        for (const auto& v : vertices) {
            require(v.vertex >= 0 && v.vertex < vertexCount, "frozen vertices are vertices of the mesh");
            require(v.line >= 1 && v.line <= lines, "an index's line is inside the text");
            require(v.line >= lastLine, "indices come in file order");
            lastLine = v.line;
        }
    });
    return 0;
}
