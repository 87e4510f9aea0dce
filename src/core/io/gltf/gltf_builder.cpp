#include "core/io/gltf/gltf_builder.hpp"

#include <algorithm>
#include <charconv>
#include <limits>
#include <stdexcept>

#include "core/io/number_format.hpp"

namespace marionette::gltf {

namespace {

std::string base64(const std::vector<std::uint8_t>& in) {
    static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    out.reserve((in.size() + 2) / 3 * 4);
    std::size_t i = 0;
    for (; i + 2 < in.size(); i += 3) {
        const std::uint32_t v = (std::uint32_t(in[i]) << 16) | (std::uint32_t(in[i + 1]) << 8) | in[i + 2];
        for (int s = 18; s >= 0; s -= 6) out.push_back(table[(v >> s) & 63]);
    }
    if (i + 1 == in.size()) {
        const std::uint32_t v = std::uint32_t(in[i]) << 16;
        out += {table[(v >> 18) & 63], table[(v >> 12) & 63], '=', '='};
    } else if (i + 2 == in.size()) {
        const std::uint32_t v = (std::uint32_t(in[i]) << 16) | (std::uint32_t(in[i + 1]) << 8);
        out += {table[(v >> 18) & 63], table[(v >> 12) & 63], table[(v >> 6) & 63], '='};
    }
    return out;
}

void appendU32(std::vector<std::uint8_t>& out, std::uint32_t v) {
    for (int k = 0; k < 4; ++k) out.push_back(std::uint8_t(v >> (8 * k)));
}

}  // namespace

double jsonNumber(float value) {
    const std::string text = shortest(value);
    double out = 0.0;
    std::from_chars(text.data(), text.data() + text.size(), out);  // no locale, unlike std::stod
    return out;
}

int GltfBuilder::append(const char* array, Json value) {
    Json& a = json[array];
    if (a.is_null()) a = Json::array();
    a.push_back(std::move(value));
    return static_cast<int>(a.size()) - 1;
}

int GltfBuilder::addView(const void* data, std::size_t bytes, int target) {
    while (bin.size() % 4) bin.push_back(0);
    const std::size_t offset = bin.size();
    bin.resize(offset + bytes);
    if (bytes) std::memcpy(bin.data() + offset, data, bytes);
    Json view = {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", bytes}};
    if (target) view["target"] = target;
    return append("bufferViews", std::move(view));
}

int GltfBuilder::addAccessor(int view, int componentType, std::size_t count, const char* type, const std::vector<float>& min,
                             const std::vector<float>& max, bool normalized) {
    Json a = {{"bufferView", view}, {"componentType", componentType}, {"count", count}, {"type", type}};
    if (normalized) a["normalized"] = true;
    if (!min.empty()) {
        Json lo = Json::array(), hi = Json::array();
        for (float v : min) lo.push_back(jsonNumber(v));
        for (float v : max) hi.push_back(jsonNumber(v));
        a["min"] = std::move(lo);
        a["max"] = std::move(hi);
    }
    return append("accessors", std::move(a));
}

int GltfBuilder::addFloats(std::span<const float> values, int components, const char* type, int target, bool bounds) {
    const std::size_t count = values.size() / std::size_t(components);
    std::vector<float> lo, hi;
    if (bounds) {
        lo.assign(std::size_t(components), std::numeric_limits<float>::infinity());
        hi.assign(std::size_t(components), -std::numeric_limits<float>::infinity());
        for (std::size_t e = 0; e < count; ++e)
            for (int c = 0; c < components; ++c) {
                const float v = values[e * std::size_t(components) + std::size_t(c)];
                lo[std::size_t(c)] = std::min(lo[std::size_t(c)], v);
                hi[std::size_t(c)] = std::max(hi[std::size_t(c)], v);
            }
    }
    const int view = addView(values.data(), values.size_bytes(), target);
    return addAccessor(view, kFloat, count, type, lo, hi);
}

std::vector<std::uint8_t> GltfBuilder::finish(bool binary) {
    while (bin.size() % 4) bin.push_back(0);
    if (!bin.empty()) {
        Json buffer = {{"byteLength", bin.size()}};
        if (!binary) buffer["uri"] = "data:application/octet-stream;base64," + base64(bin);
        json["buffers"] = Json::array({std::move(buffer)});
    }
    std::string text = json.dump(binary ? -1 : 1);
    if (!binary) {
        text.push_back('\n');
        return {text.begin(), text.end()};
    }
    while (text.size() % 4) text.push_back(' ');  // the JSON chunk is padded with spaces
    const std::uint64_t total = 12 + 8 + text.size() + (bin.empty() ? 0 : 8 + bin.size());
    if (total > std::numeric_limits<std::uint32_t>::max()) throw std::runtime_error("the file would be over 4 GB, more than a .glb holds");
    std::vector<std::uint8_t> out;
    out.reserve(std::size_t(total));
    appendU32(out, 0x46546C67);  // "glTF"
    appendU32(out, 2);
    appendU32(out, std::uint32_t(total));
    appendU32(out, std::uint32_t(text.size()));
    appendU32(out, 0x4E4F534A);  // "JSON"
    out.insert(out.end(), text.begin(), text.end());
    if (!bin.empty()) {
        appendU32(out, std::uint32_t(bin.size()));
        appendU32(out, 0x004E4942);  // "BIN\0"
        out.insert(out.end(), bin.begin(), bin.end());
    }
    return out;
}

}  // namespace marionette::gltf
