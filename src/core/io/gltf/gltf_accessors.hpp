// Reading glTF accessors into plain arrays, with every bound checked first: the accessor's
// bytes inside its buffer view, the view inside its buffer, sparse indices and values
// inside theirs, indices below the count. Element e, component c of an accessor goes to
// out[e * components + c]. Dense data is read straight from the buffer (strided or packed),
// then the sparse substitutions are applied; an accessor without a buffer view is zeros.
//
// Floats come back as they are; normalized integers are mapped to [0, 1] (unsigned) or
// [-1, 1] (signed) as the spec says; other integers keep their value. Internal to io/gltf/.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/io/gltf/gltf_document.hpp"

namespace marionette::gltf {

// Which types an accessor may have where it is used.
struct AccessorUse {
    std::string where;      // the pointer of the reference, for messages: "/meshes/0/primitives/1/attributes/POSITION"
    int type = 0;           // TINYGLTF_TYPE_SCALAR, _VEC2, ...
    bool allowFloat = true;
    bool allowUnsignedByte = true, allowUnsignedShort = true, allowUnsignedInt = true;
    bool allowSigned = true;  // BYTE, SHORT
};

class Accessors {
public:
    explicit Accessors(const Document& doc) : doc_(doc) {}

    // The accessor `index` refers to, checked against `use` and its bounds (once per accessor).
    const tinygltf::Accessor& get(int index, const AccessorUse& use) const;
    std::size_t count(int index, const AccessorUse& use) const { return get(index, use).count; }

    void readFloats(int index, const AccessorUse& use, std::vector<float>& out) const;
    // Integer accessors (indices, joints) as unsigned values; a float accessor is refused.
    void readUints(int index, const AccessorUse& use, std::vector<std::uint32_t>& out) const;

private:
    void checkBounds(int index) const;
    template <class T>
    void read(int index, const AccessorUse& use, std::vector<T>& out) const;

    const Document& doc_;
    mutable std::vector<char> checked_;
};

// Components of an accessor type (3 for VEC3, 16 for MAT4); 0 for an unknown type.
int componentsOf(int type);
const char* typeName(int type);

}  // namespace marionette::gltf
