// Wavefront OBJ, as real files have it: `v x y z [w]` and `f` records with `a`, `a/b`,
// `a/b/c` or `a//c` corners, negative (relative) indices, polygons (fan-triangulated),
// comments, CRLF, exponents. Texture coordinates (`vt u v`) come with the faces that name
// them, `usemtl` starts a part with that material, `mtllib` names the material libraries
// (obj_materials.hpp reads them); every other record (`vn`, `o`, `g`, `s`, `l`, ...) is
// skipped. Normals in the file are ignored: they are made on the fly.
//
// Texture coordinates are per vertex when every face gives a vertex the same one; where
// faces disagree (a UV seam) they stay per corner (Mesh::uvTriangles). Corners without
// one get (0, 0) when other faces have them.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/rig/mesh.hpp"

namespace marionette {

struct ObjContents {
    Mesh mesh;                                // parts' `material` index materialNames
    std::vector<std::string> materialNames;   // in the order usemtl first names them
    std::vector<std::string> libraries;       // mtllib file names, as written
};

ObjContents parseObjContents(std::string_view text, const std::string& source);
Mesh parseObj(std::string_view text, const std::string& source);
Mesh readObj(const std::string& path);

}  // namespace marionette
