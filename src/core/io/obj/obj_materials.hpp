// An OBJ's materials: the `.mtl` libraries its `mtllib` records name (beside the OBJ),
// with `newmtl NAME`, `Kd r g b` (the base color) and `map_Kd [options] FILE` (the base
// color texture, decoded with stb_image). Other statements are skipped. A library or an
// image that cannot be read is a warning, not an error: the mesh still loads, its parts
// then drawn in the plain color.
#pragma once

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "core/io/obj/obj_reader.hpp"
#include "core/rig/material.hpp"

namespace marionette {

struct MtlMaterial {
    Vec4 color = Vec4::Ones();
    std::string texture;  // map_Kd's file name as written, "" for none
};

// Throws InputError (file:line) for a malformed statement.
std::map<std::string, MtlMaterial> parseMtl(std::string_view text, const std::string& source);

struct ObjWithMaterials {
    Mesh mesh;
    std::vector<Material> materials;  // one per material name the OBJ uses, as its parts index them
    std::vector<std::string> warnings;
};

// Reads an OBJ and the materials of its libraries.
ObjWithMaterials readObjWithMaterials(const std::string& path);

}  // namespace marionette
