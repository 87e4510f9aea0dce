// Fuzzes parseMtl, the .mtl reader behind an OBJ's `mtllib`, then checks what it accepted
// the way readObjWithMaterials and the renderer use it: every color a finite base color in
// [0, 1] with alpha 1 (the shader takes it as it is), every texture a file name to open.
#include <cstddef>
#include <cstdint>

#include "core/io/obj/obj_materials.hpp"
#include "fuzz_support.hpp"

using namespace marionette;
using marionette::fuzz::require;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text = fuzz::asText(data, size);
    fuzz::acceptOrReject(text, "fuzz.mtl", [&] {
        for (const auto& [name, m] : parseMtl(text, "fuzz.mtl")) {
            require(!name.empty(), "a material has a name");
            for (int c = 0; c < 3; ++c) require(m.color[c] >= 0.0f && m.color[c] <= 1.0f, "colors are in [0, 1]");
            require(m.color[3] == 1.0f, "a material is opaque");
            for (char ch : m.texture) require(ch != '\n' && ch != '\r' && ch != ' ' && ch != '\t', "a texture name is one field");
        }
    });
    return 0;
}
