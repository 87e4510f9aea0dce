// What the glTF writer builds a file from: one binary buffer of views and accessors, and
// the JSON beside it. Floats go into the JSON as the shortest decimals that read back as
// the same float. Internal to io/gltf/.
#pragma once

#include <cstdint>
#include <cstring>
#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <vector>

#include "core/math.hpp"

namespace marionette::gltf {

using Json = nlohmann::ordered_json;

// The float as a JSON number that reads back as exactly this float.
double jsonNumber(float value);

// Component types and targets, as glTF numbers them.
enum : int {
    kUnsignedByte = 5121,
    kUnsignedShort = 5123,
    kUnsignedInt = 5125,
    kFloat = 5126,
    kArrayBuffer = 34962,
    kElementArrayBuffer = 34963,
};

class GltfBuilder {
public:
    Json json = Json::object();
    std::vector<std::uint8_t> bin;

    // A buffer view of the bytes (4-byte aligned in the buffer); target 0 for none.
    int addView(const void* data, std::size_t bytes, int target = 0);
    // An accessor over a whole view. min/max (one per component) are written when given.
    int addAccessor(int view, int componentType, std::size_t count, const char* type, const std::vector<float>& min = {},
                    const std::vector<float>& max = {}, bool normalized = false);
    // A packed array of floats as a view and an accessor with its bounds when `bounds`.
    int addFloats(std::span<const float> values, int components, const char* type, int target, bool bounds);
    // Appends to json[array] and returns the new element's index.
    int append(const char* array, Json value);

    // The finished file: GLB container, or JSON with the buffer as a data: URI.
    std::vector<std::uint8_t> finish(bool binary);
};

}  // namespace marionette::gltf
