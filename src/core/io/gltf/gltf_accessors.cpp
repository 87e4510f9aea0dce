#include "core/io/gltf/gltf_accessors.hpp"

#include <algorithm>
#include <cstring>
#include <limits>

namespace marionette::gltf {

namespace {

int componentBytes(int componentType) {
    switch (componentType) {
        case TINYGLTF_COMPONENT_TYPE_BYTE:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
        case TINYGLTF_COMPONENT_TYPE_SHORT:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
        case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
        default: return 0;  // INT and DOUBLE are not glTF 2.0 accessor types
    }
}

const char* componentName(int componentType) {
    switch (componentType) {
        case TINYGLTF_COMPONENT_TYPE_BYTE: return "BYTE";
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return "UNSIGNED_BYTE";
        case TINYGLTF_COMPONENT_TYPE_SHORT: return "SHORT";
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return "UNSIGNED_SHORT";
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return "UNSIGNED_INT";
        case TINYGLTF_COMPONENT_TYPE_FLOAT: return "FLOAT";
        default: return "an unknown component type";
    }
}

// How many elements of `elementBytes`, `stride` apart, fit in `bytes` from `offset`.
std::uint64_t elementsThatFit(std::uint64_t bytes, std::uint64_t offset, std::uint64_t elementBytes, std::uint64_t stride) {
    if (offset > bytes || bytes - offset < elementBytes) return 0;
    return (bytes - offset - elementBytes) / stride + 1;
}

// Converts one component to T.
template <class T>
T convert(const std::uint8_t* p, int componentType, bool normalized) {
    switch (componentType) {
        case TINYGLTF_COMPONENT_TYPE_FLOAT: {
            float f;
            std::memcpy(&f, p, 4);
            return static_cast<T>(f);
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: {
            const std::uint8_t v = *p;
            if constexpr (std::is_floating_point_v<T>) return normalized ? T(v) / T(255) : T(v);
            return T(v);
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
            std::uint16_t v;
            std::memcpy(&v, p, 2);
            if constexpr (std::is_floating_point_v<T>) return normalized ? T(v) / T(65535) : T(v);
            return T(v);
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
            std::uint32_t v;
            std::memcpy(&v, p, 4);
            return T(v);
        }
        case TINYGLTF_COMPONENT_TYPE_BYTE: {
            const auto v = static_cast<std::int8_t>(*p);
            if constexpr (std::is_floating_point_v<T>) return normalized ? std::max(T(v) / T(127), T(-1)) : T(v);
            return T(v);
        }
        case TINYGLTF_COMPONENT_TYPE_SHORT: {
            std::int16_t v;
            std::memcpy(&v, p, 2);
            if constexpr (std::is_floating_point_v<T>) return normalized ? std::max(T(v) / T(32767), T(-1)) : T(v);
            return T(v);
        }
        default: return T(0);
    }
}

// `count` elements of `components` each from `base`, `stride` bytes apart, into out.
template <class T>
void readDense(const std::uint8_t* base, std::size_t stride, std::size_t count, int components, int componentType,
               bool normalized, T* out) {
    const int bytes = componentBytes(componentType);
    if constexpr (std::is_same_v<T, float>) {
        if (componentType == TINYGLTF_COMPONENT_TYPE_FLOAT) {
            const std::size_t elementBytes = std::size_t(components) * 4;
            if (stride == elementBytes) {
                std::memcpy(out, base, count * elementBytes);  // packed floats: the common case, one copy
            } else {
                for (std::size_t e = 0; e < count; ++e) std::memcpy(out + e * components, base + e * stride, elementBytes);
            }
            return;
        }
    }
    for (std::size_t e = 0; e < count; ++e)
        for (int c = 0; c < components; ++c)
            out[e * components + c] = convert<T>(base + e * stride + std::size_t(c) * bytes, componentType, normalized);
}

}  // namespace

int componentsOf(int type) {
    switch (type) {
        case TINYGLTF_TYPE_SCALAR: return 1;
        case TINYGLTF_TYPE_VEC2: return 2;
        case TINYGLTF_TYPE_VEC3: return 3;
        case TINYGLTF_TYPE_VEC4: return 4;
        case TINYGLTF_TYPE_MAT2: return 4;
        case TINYGLTF_TYPE_MAT3: return 9;
        case TINYGLTF_TYPE_MAT4: return 16;
        default: return 0;
    }
}

const char* typeName(int type) {
    switch (type) {
        case TINYGLTF_TYPE_SCALAR: return "SCALAR";
        case TINYGLTF_TYPE_VEC2: return "VEC2";
        case TINYGLTF_TYPE_VEC3: return "VEC3";
        case TINYGLTF_TYPE_VEC4: return "VEC4";
        case TINYGLTF_TYPE_MAT2: return "MAT2";
        case TINYGLTF_TYPE_MAT3: return "MAT3";
        case TINYGLTF_TYPE_MAT4: return "MAT4";
        default: return "an unknown type";
    }
}

void Accessors::checkBounds(int index) const {
    const tinygltf::Model& m = doc_.model;
    const std::string& src = doc_.source;
    const std::string at = pointer("accessors", index);
    const tinygltf::Accessor& a = m.accessors[std::size_t(index)];
    const int bytes = componentBytes(a.componentType);
    const int components = componentsOf(a.type);
    if (bytes == 0) fail(src, at, std::string("componentType ") + std::to_string(a.componentType) + " is not a glTF 2.0 component type");
    if (components == 0) fail(src, at, "type is not one of SCALAR, VEC2, VEC3, VEC4, MAT2, MAT3, MAT4");
    if (a.count < 1 || a.count > std::size_t(std::numeric_limits<std::int32_t>::max()))
        fail(src, at, "count " + std::to_string(a.count) + " is out of range (1 .. 2^31-1)");
    const std::uint64_t elementBytes = std::uint64_t(bytes) * components;

    // A buffer view, checked against its buffer; returns the view's bytes.
    auto view = [&](int v, const std::string& from) -> const tinygltf::BufferView& {
        if (v < 0 || v >= int(m.bufferViews.size()))
            fail(src, from, "bufferView " + std::to_string(v) + " does not exist (the file has " +
                                std::to_string(m.bufferViews.size()) + ")");
        const tinygltf::BufferView& bv = m.bufferViews[std::size_t(v)];
        const std::string vat = pointer("bufferViews", v);
        if (bv.buffer < 0 || bv.buffer >= int(m.buffers.size()))
            fail(src, vat, "buffer " + std::to_string(bv.buffer) + " does not exist (the file has " +
                               std::to_string(m.buffers.size()) + ")");
        const std::uint64_t have = m.buffers[std::size_t(bv.buffer)].data.size();
        if (bv.byteOffset > have || bv.byteLength > have - bv.byteOffset)
            fail(src, vat, "bytes " + std::to_string(bv.byteOffset) + " .. " + std::to_string(bv.byteOffset + bv.byteLength) +
                               " exceed buffer " + std::to_string(bv.buffer) + " (" + std::to_string(have) + " bytes)");
        return bv;
    };

    if (a.bufferView >= 0) {
        const tinygltf::BufferView& bv = view(a.bufferView, at);
        const std::uint64_t stride = bv.byteStride ? bv.byteStride : elementBytes;
        // Misaligned strides and offsets break the spec's alignment rule, but they read fine
        // (components are copied out byte by byte): only a stride shorter than an element is fatal.
        if (bv.byteStride && bv.byteStride < elementBytes)
            fail(src, pointer("bufferViews", a.bufferView),
                 "byteStride " + std::to_string(bv.byteStride) + " is shorter than a " + typeName(a.type) + " of " +
                     componentName(a.componentType) + " (" + std::to_string(elementBytes) + " bytes)");
        const std::uint64_t fit = elementsThatFit(bv.byteLength, a.byteOffset, elementBytes, stride);
        if (a.count > fit)
            fail(src, at, "count " + std::to_string(a.count) + " exceeds its buffer view (" + std::to_string(fit) +
                              " elements)");
    }
    if (a.sparse.isSparse) {
        const std::string sat = at + "/sparse";
        const auto& s = a.sparse;
        if (s.count < 1 || std::size_t(s.count) > a.count)
            fail(src, sat, "count " + std::to_string(s.count) + " is out of range (1 .. the accessor's " +
                               std::to_string(a.count) + ")");
        const int indexBytes = componentBytes(s.indices.componentType);
        if (indexBytes == 0 || s.indices.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT ||
            s.indices.componentType == TINYGLTF_COMPONENT_TYPE_BYTE || s.indices.componentType == TINYGLTF_COMPONENT_TYPE_SHORT)
            fail(src, sat + "/indices", "componentType must be UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT");
        const tinygltf::BufferView& iv = view(s.indices.bufferView, sat + "/indices");
        if (s.indices.byteOffset < 0 ||
            elementsThatFit(iv.byteLength, std::uint64_t(s.indices.byteOffset), indexBytes, indexBytes) < std::uint64_t(s.count))
            fail(src, sat + "/indices", std::to_string(s.count) + " indices exceed buffer view " +
                                            std::to_string(s.indices.bufferView));
        const tinygltf::BufferView& vv = view(s.values.bufferView, sat + "/values");
        if (s.values.byteOffset < 0 ||
            elementsThatFit(vv.byteLength, std::uint64_t(s.values.byteOffset), elementBytes, elementBytes) < std::uint64_t(s.count))
            fail(src, sat + "/values", std::to_string(s.count) + " values exceed buffer view " +
                                           std::to_string(s.values.bufferView));
        const std::uint8_t* p =
            m.buffers[std::size_t(iv.buffer)].data.data() + iv.byteOffset + std::size_t(s.indices.byteOffset);
        for (int k = 0; k < s.count; ++k) {
            const auto i = convert<std::uint64_t>(p + std::size_t(k) * indexBytes, s.indices.componentType, false);
            if (i >= a.count)
                fail(src, sat + "/indices", "index " + std::to_string(i) + " (entry " + std::to_string(k) +
                                                ") is past the accessor's " + std::to_string(a.count) + " elements");
        }
    }
}

const tinygltf::Accessor& Accessors::get(int index, const AccessorUse& use) const {
    const tinygltf::Model& m = doc_.model;
    if (index < 0 || index >= int(m.accessors.size()))
        fail(doc_.source, use.where,
             "accessor " + std::to_string(index) + " does not exist (the file has " + std::to_string(m.accessors.size()) + ")");
    if (checked_.size() != m.accessors.size()) checked_.assign(m.accessors.size(), 0);
    if (!checked_[std::size_t(index)]) {
        checkBounds(index);
        checked_[std::size_t(index)] = 1;
    }
    const tinygltf::Accessor& a = m.accessors[std::size_t(index)];
    const std::string at = pointer("accessors", index);
    if (a.type != use.type)
        fail(doc_.source, at, std::string("is a ") + typeName(a.type) + ", but " + use.where + " needs a " + typeName(use.type));
    const int c = a.componentType;
    const bool allowed = (c == TINYGLTF_COMPONENT_TYPE_FLOAT && use.allowFloat) ||
                         (c == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && use.allowUnsignedByte) ||
                         (c == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT && use.allowUnsignedShort) ||
                         (c == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT && use.allowUnsignedInt) ||
                         ((c == TINYGLTF_COMPONENT_TYPE_BYTE || c == TINYGLTF_COMPONENT_TYPE_SHORT) && use.allowSigned);
    if (!allowed) fail(doc_.source, at, std::string("has component type ") + componentName(c) + ", which " + use.where + " cannot use");
    return a;
}

template <class T>
void Accessors::read(int index, const AccessorUse& use, std::vector<T>& out) const {
    const tinygltf::Accessor& a = get(index, use);
    const tinygltf::Model& m = doc_.model;
    const int components = componentsOf(a.type);
    const std::size_t elementBytes = std::size_t(componentBytes(a.componentType)) * components;
    out.assign(a.count * components, T(0));
    if (a.bufferView >= 0) {
        const tinygltf::BufferView& bv = m.bufferViews[std::size_t(a.bufferView)];
        const std::uint8_t* base = m.buffers[std::size_t(bv.buffer)].data.data() + bv.byteOffset + a.byteOffset;
        readDense(base, bv.byteStride ? bv.byteStride : elementBytes, a.count, components, a.componentType, a.normalized,
                  out.data());
    }
    if (a.sparse.isSparse) {
        const auto& s = a.sparse;
        const tinygltf::BufferView& iv = m.bufferViews[std::size_t(s.indices.bufferView)];
        const tinygltf::BufferView& vv = m.bufferViews[std::size_t(s.values.bufferView)];
        const std::uint8_t* indices = m.buffers[std::size_t(iv.buffer)].data.data() + iv.byteOffset + std::size_t(s.indices.byteOffset);
        const std::uint8_t* values = m.buffers[std::size_t(vv.buffer)].data.data() + vv.byteOffset + std::size_t(s.values.byteOffset);
        const int indexBytes = componentBytes(s.indices.componentType);
        for (int k = 0; k < s.count; ++k) {
            const auto e = convert<std::uint64_t>(indices + std::size_t(k) * indexBytes, s.indices.componentType, false);
            readDense(values + std::size_t(k) * elementBytes, elementBytes, 1, components, a.componentType, a.normalized,
                      out.data() + e * components);
        }
    }
}

void Accessors::readFloats(int index, const AccessorUse& use, std::vector<float>& out) const { read(index, use, out); }

void Accessors::readUints(int index, const AccessorUse& use, std::vector<std::uint32_t>& out) const {
    AccessorUse integers = use;
    integers.allowFloat = false;
    integers.allowSigned = false;
    read(index, integers, out);
}

}  // namespace marionette::gltf
