#include "core/meshik/handles_file.hpp"

#include <unordered_map>

#include "core/io/number_format.hpp"
#include "core/io/text_scanner.hpp"

namespace marionette::meshik {

namespace {
int parseVertex(const TextScanner& in, std::string_view field, int vertexCount) {
    const std::int64_t v = in.parseInt(field, "vertex");
    if (v < 0 || v >= vertexCount)
        in.fail("vertex " + quoted(field) + " is not a vertex of the mesh, which has " + std::to_string(vertexCount) +
                " (0-based: 0.." + std::to_string(vertexCount - 1) + ")");
    return static_cast<int>(v);
}
}  // namespace

std::vector<HandleLine> parseHandles(std::string_view text, const std::string& source, int vertexCount) {
    TextScanner in(text, source);
    std::vector<HandleLine> out;
    std::unordered_map<int, int> lineOf;
    while (in.nextLine()) {
        const auto& f = in.fields();
        if (f.empty()) continue;
        if (f.size() != 4)
            in.fail("expected 'VERTEX X Y Z' (a 0-based vertex index and its target), got " + std::to_string(f.size()) +
                    " fields");
        HandleLine h;
        h.vertex = parseVertex(in, f[0], vertexCount);
        h.target = Vec3(in.parseFloat(f[1], "X"), in.parseFloat(f[2], "Y"), in.parseFloat(f[3], "Z"));
        h.line = in.lineNumber();
        const auto [it, fresh] = lineOf.emplace(h.vertex, h.line);
        if (!fresh)
            in.fail("vertex " + std::to_string(h.vertex) + " already has a handle (line " + std::to_string(it->second) +
                    ")");
        out.push_back(h);
    }
    if (out.empty()) throw InputError(source, 0, "no handles: each line is 'VERTEX X Y Z'");
    return out;
}

std::vector<HandleLine> readHandles(const std::string& path, int vertexCount) {
    return parseHandles(readTextFile(path), path, vertexCount);
}

std::vector<VertexLine> parseVertexList(std::string_view text, const std::string& source, int vertexCount) {
    TextScanner in(text, source);
    std::vector<VertexLine> out;
    while (in.nextLine())
        for (std::string_view field : in.fields())
            out.push_back({parseVertex(in, field, vertexCount), in.lineNumber()});
    return out;
}

std::vector<VertexLine> readVertexList(const std::string& path, int vertexCount) {
    return parseVertexList(readTextFile(path), path, vertexCount);
}

std::string formatHandles(const std::vector<HandleLine>& handles) {
    std::string out = "# VERTEX X Y Z (0-based vertex index, target position)\n";
    for (const HandleLine& h : handles) {
        out += std::to_string(h.vertex);
        for (int c = 0; c < 3; ++c) {
            out += ' ';
            appendShortest(out, h.target[c]);
        }
        out += '\n';
    }
    return out;
}

}  // namespace marionette::meshik
