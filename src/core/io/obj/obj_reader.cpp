#include "core/io/obj/obj_reader.hpp"

#include <algorithm>
#include <limits>

#include "core/io/simple_decimal.hpp"
#include "core/io/text_scanner.hpp"

namespace marionette {

namespace {

constexpr std::uint32_t kNoUv = std::numeric_limits<std::uint32_t>::max();

// A face corner's vertex index (before the first '/') and texture index (between the first
// and second '/'; empty when there is none).
std::string_view vertexField(std::string_view corner) {
    const std::size_t slash = corner.find('/');
    return slash == std::string_view::npos ? corner : corner.substr(0, slash);
}
std::string_view uvField(std::string_view corner) {
    const std::size_t slash = corner.find('/');
    if (slash == std::string_view::npos) return {};
    const std::string_view rest = corner.substr(slash + 1);
    return rest.substr(0, rest.find('/'));
}

// One index of a face: 1-based, or negative counting back from the last defined so far.
// Positive ones may name elements defined later; the caller checks them at the end.
std::uint32_t resolveIndex(TextScanner& in, std::string_view field, std::int64_t count, const char* what,
                           std::int64_t& maxIndex, int& maxIndexLine) {
    const std::int64_t i = in.parseInt(field, what);
    if (i > 0) {
        if (i > maxIndex) {
            maxIndex = i;
            maxIndexLine = in.lineNumber();
        }
        if (i > std::numeric_limits<std::uint32_t>::max() / 2) in.fail(std::string(what) + " " + std::to_string(i) + " out of range");
        return static_cast<std::uint32_t>(i - 1);
    }
    if (i < 0) {
        const std::int64_t zeroBased = count + i;
        if (zeroBased < 0) {
            std::string element(what);  // "vertex index" -> "vertex"
            element.erase(element.rfind(" index"));
            in.fail("relative " + std::string(what) + " " + std::to_string(i) + " reaches before the first " + element +
                    " (" + std::to_string(count) + " defined so far)");
        }
        return static_cast<std::uint32_t>(zeroBased);
    }
    in.fail(std::string(what) + " 0 (OBJ indices start at 1)");
}

// The common records in one pass, without splitting the line into fields: "v x y z" with
// three plain decimals, and "f a b c" with three plain 1-based indices (no '/', no sign, at
// most 9 digits, so never out of range). They give exactly what the general path gives;
// anything else (more fields, other number forms, a bad value) returns false and takes the
// general path, which reads it or says what is wrong.
const char* skipSeparators(const char* p, const char* end) {
    while (p != end && isFieldSeparator(*p)) ++p;
    return p;
}

bool plainVertex(std::string_view line, Vec3& out) {
    const char* p = line.data() + 2;  // after "v" and one separator
    const char* const end = line.data() + line.size();
    double c[3];
    for (double& x : c) {
        p = skipSeparators(p, end);
        if (p == end || !(p = scanSimpleDecimal(p, end, x))) return false;
    }
    if (skipSeparators(p, end) != end) return false;
    out = Vec3(static_cast<float>(c[0]), static_cast<float>(c[1]), static_cast<float>(c[2]));
    return true;
}

bool plainTriangle(std::string_view line, std::uint32_t (&corner)[3]) {
    const char* p = line.data() + 2;  // after "f" and one separator
    const char* const end = line.data() + line.size();
    for (std::uint32_t& index : corner) {
        p = skipSeparators(p, end);
        std::uint32_t value = 0;
        int digits = 0;
        for (; p != end && !isFieldSeparator(*p); ++p) {
            const auto d = static_cast<unsigned>(*p - '0');
            if (d > 9 || ++digits > 9) return false;
            value = value * 10 + d;
        }
        if (value == 0) return false;  // no digits, or index 0: the general path says why
        index = value;
    }
    return skipSeparators(p, end) == end;
}

// Per-vertex coordinates when the corners of each vertex agree; per corner otherwise.
void settleUvs(Mesh& mesh, std::vector<Vec2>& pool, std::vector<Triangle>& cornerUvs) {
    bool missing = false;
    for (const Triangle& t : cornerUvs)
        for (std::uint32_t i : t) missing |= i == kNoUv;
    if (missing) {
        pool.push_back(Vec2::Zero());
        for (Triangle& t : cornerUvs)
            for (std::uint32_t& i : t)
                if (i == kNoUv) i = static_cast<std::uint32_t>(pool.size() - 1);
    }
    std::vector<std::uint32_t> first(mesh.positions.size(), kNoUv);
    bool agree = true;
    for (std::size_t t = 0; t < cornerUvs.size() && agree; ++t)
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t v = mesh.triangles[t][k], uv = cornerUvs[t][k];
            if (first[v] == kNoUv) first[v] = uv;
            else if (first[v] != uv && pool[first[v]] != pool[uv]) agree = false;
        }
    if (agree) {
        mesh.uvs.assign(mesh.positions.size(), Vec2::Zero());
        for (std::size_t v = 0; v < first.size(); ++v)
            if (first[v] != kNoUv) mesh.uvs[v] = pool[first[v]];
    } else {
        mesh.uvs = std::move(pool);
        mesh.uvTriangles = std::move(cornerUvs);
    }
}

}  // namespace

ObjContents parseObjContents(std::string_view text, const std::string& source) {
    TextScanner in(text, source);
    ObjContents out;
    Mesh& mesh = out.mesh;
    // Room for as many vertices and triangles as the file has lines, so that neither array
    // moves while it grows (untouched room costs no memory).
    const auto lines = static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')) + 1;
    mesh.positions.reserve(lines);
    mesh.triangles.reserve(lines);
    // Positive indices may name vertices defined later in the file; they are checked at the
    // end, against the line of the largest one. The same for texture coordinates.
    std::int64_t maxIndex = 0, maxUv = 0;
    int maxIndexLine = 0, maxUvLine = 0;
    std::vector<std::uint32_t> polygon, polygonUv;
    std::vector<Vec2> uvPool;
    std::vector<Triangle> cornerUvs;  // per triangle, once any face has texture coordinates
    bool anyFaceUv = false;
    int material = -1;
    auto closePart = [&] {
        const auto n = static_cast<std::uint32_t>(mesh.triangles.size());
        const std::uint32_t start = mesh.parts.empty() ? 0 : mesh.parts.back().firstTriangle + mesh.parts.back().triangleCount;
        if (n > start) mesh.parts.push_back({material >= 0 ? out.materialNames[std::size_t(material)] : "", start, n - start, material});
    };
    while (in.nextLine()) {
        const std::string_view line = in.line();
        if (line.size() > 2 && isFieldSeparator(line[1])) {
            Vec3 p;
            std::uint32_t corner[3];
            if (line[0] == 'v' && plainVertex(line, p)) {
                mesh.positions.push_back(p);
                if (mesh.positions.size() > std::numeric_limits<std::uint32_t>::max() / 2) in.fail("too many vertices");
                continue;
            }
            if (line[0] == 'f' && plainTriangle(line, corner)) {
                for (std::uint32_t i : corner)
                    if (i > maxIndex) {
                        maxIndex = i;
                        maxIndexLine = in.lineNumber();
                    }
                mesh.triangles.push_back({corner[0] - 1, corner[1] - 1, corner[2] - 1});
                if (anyFaceUv) cornerUvs.push_back({kNoUv, kNoUv, kNoUv});
                continue;
            }
        }
        const auto& f = in.fields();
        if (f.empty()) continue;
        if (f[0] == "v") {
            if (f.size() != 4 && f.size() != 5 && f.size() != 7)
                in.fail("expected 'v x y z', got " + std::to_string(f.size() - 1) + " numbers");
            mesh.positions.emplace_back(in.parseFloat(f[1], "x"), in.parseFloat(f[2], "y"), in.parseFloat(f[3], "z"));
            for (std::size_t k = 4; k < f.size(); ++k) in.parseFloat(f[k], "vertex component");
            if (mesh.positions.size() > std::numeric_limits<std::uint32_t>::max() / 2) in.fail("too many vertices");
        } else if (f[0] == "f") {
            if (f.size() < 4) in.fail("a face needs at least 3 vertices, got " + std::to_string(f.size() - 1));
            polygon.clear();
            polygonUv.clear();
            for (std::size_t k = 1; k < f.size(); ++k) {
                polygon.push_back(resolveIndex(in, vertexField(f[k]), std::int64_t(mesh.positions.size()), "vertex index",
                                               maxIndex, maxIndexLine));
                const std::string_view uv = uvField(f[k]);
                polygonUv.push_back(uv.empty() ? kNoUv
                                               : resolveIndex(in, uv, std::int64_t(uvPool.size()), "texture coordinate index",
                                                              maxUv, maxUvLine));
            }
            const bool faceUv = polygonUv[0] != kNoUv;
            if (faceUv && !anyFaceUv) {
                anyFaceUv = true;
                cornerUvs.assign(mesh.triangles.size(), Triangle{kNoUv, kNoUv, kNoUv});
            }
            for (std::size_t k = 1; k + 1 < polygon.size(); ++k) {
                mesh.triangles.push_back({polygon[0], polygon[k], polygon[k + 1]});
                if (anyFaceUv) cornerUvs.push_back({polygonUv[0], polygonUv[k], polygonUv[k + 1]});
            }
        } else if (f[0] == "vt") {
            if (f.size() < 2 || f.size() > 4) in.fail("expected 'vt u [v [w]]', got " + std::to_string(f.size() - 1) + " numbers");
            uvPool.emplace_back(in.parseFloat(f[1], "u"), f.size() > 2 ? in.parseFloat(f[2], "v") : 0.0f);
            if (uvPool.size() > std::numeric_limits<std::uint32_t>::max() / 2) in.fail("too many texture coordinates");
        } else if (f[0] == "usemtl") {
            const std::string name = f.size() > 1 ? std::string(f[1]) : "";
            int index = -1;
            for (std::size_t m = 0; m < out.materialNames.size(); ++m)
                if (out.materialNames[m] == name) index = int(m);
            if (index < 0) {
                index = int(out.materialNames.size());
                out.materialNames.push_back(name);
            }
            if (index != material) {
                closePart();
                material = index;
            }
        } else if (f[0] == "mtllib") {
            for (std::size_t k = 1; k < f.size(); ++k) out.libraries.emplace_back(f[k]);
        }
        // Every other record is valid OBJ that skinning has no use for.
    }
    if (mesh.positions.empty()) throw InputError(source, 0, "no vertices ('v' lines)");
    if (maxIndex > static_cast<std::int64_t>(mesh.positions.size()))
        throw InputError(source, maxIndexLine,
                         "vertex index " + std::to_string(maxIndex) + " out of range (the file has " +
                             std::to_string(mesh.positions.size()) + " vertices)");
    if (maxUv > static_cast<std::int64_t>(uvPool.size()))
        throw InputError(source, maxUvLine,
                         "texture coordinate index " + std::to_string(maxUv) + " out of range (the file has " +
                             std::to_string(uvPool.size()) + ")");
    if (!out.materialNames.empty()) closePart();
    if (anyFaceUv) settleUvs(mesh, uvPool, cornerUvs);
    return out;
}

Mesh parseObj(std::string_view text, const std::string& source) { return parseObjContents(text, source).mesh; }

Mesh readObj(const std::string& path) { return parseObj(readTextFile(path), path); }

}  // namespace marionette
