// Fuzzes the handles file of `marionette meshik` (parseHandles: `VERTEX X Y Z` lines), then
// checks what it accepted: at least one handle, each on a vertex of the mesh, no vertex
// twice, finite targets, lines inside the text, and formatHandles reads back the same.
#include <climits>
#include <cstddef>
#include <cstdint>
#include <set>

#include "core/meshik/handles_file.hpp"
#include "fuzz_counts.hpp"
#include "fuzz_support.hpp"

using namespace marionette;
using marionette::fuzz::require;

namespace {
// The course models' vertex count, a small mesh, one vertex, and the largest count.
int vertexCountFor(std::size_t size) {
    static const int counts[] = {13336, 100, 1, INT_MAX};
    return counts[fuzz::nudgeOf(size)];
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text = fuzz::asText(data, size);
    const int vertexCount = vertexCountFor(size);
    fuzz::acceptOrReject(text, "fuzz-handles.txt", [&] {
        const auto handles = meshik::parseHandles(text, "fuzz-handles.txt", vertexCount);
        require(!handles.empty(), "an accepted file has a handle");
        std::set<int> seen;
        const int lines = fuzz::countLines(text);
        for (const auto& h : handles) {
            require(h.vertex >= 0 && h.vertex < vertexCount, "handles are on vertices of the mesh");
            require(seen.insert(h.vertex).second, "no vertex has two handles");
            require(h.target.allFinite(), "targets are finite");
            require(h.line >= 1 && h.line <= lines, "a handle's line is inside the text");
        }
        const auto back = meshik::parseHandles(meshik::formatHandles(handles), "fuzz-written.txt", vertexCount);
        require(back.size() == handles.size(), "the written file has every handle");
        for (std::size_t i = 0; i < back.size(); ++i)
            require(back[i].vertex == handles[i].vertex && back[i].target == handles[i].target,
                    "the written file reads back exactly");
    });
    return 0;
}
