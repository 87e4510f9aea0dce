#include "core/io/gltf/gltf_document.hpp"

#include <cstring>
#include <filesystem>
#include <limits>

#include "core/error.hpp"
#include "core/io/mapped_file.hpp"

namespace marionette::gltf {

namespace {

// Keeps every image's bytes as they are in the file: decoding waits until a material
// needs the image (gltf_materials.cpp), and a picture that stb cannot read is then a
// warning about one texture, not a file that fails to load.
// tinygltf hands over an image's bufferView without checking that it lies inside its
// buffer (found by fuzz_gltf: a heap overflow), so the bytes must be inside one of the
// model's buffers, which tinygltf has read before the images.
bool keepEncoded(tinygltf::Image* image, const int index, std::string* err, std::string*, int, int, const unsigned char* bytes,
                 int size, void* model) {
    bool inside = size == 0;
    for (const tinygltf::Buffer& b : static_cast<const tinygltf::Model*>(model)->buffers)
        inside |= size > 0 && !b.data.empty() && bytes >= b.data.data() && bytes <= b.data.data() + b.data.size() &&
                  std::size_t(size) <= std::size_t(b.data.data() + b.data.size() - bytes);
    if (!inside) {
        if (err) *err += "image " + std::to_string(index) + ": its bufferView reaches past the end of its buffer\n";
        return false;
    }
    image->image.assign(bytes, bytes + size);
    image->as_is = true;
    image->width = image->height = -1;
    return true;
}

bool noFileExists(const std::string&, void*) { return false; }
std::string sameName(const std::string& path, void*) { return path; }
bool noFileRead(std::vector<unsigned char>*, std::string* err, const std::string& path, void*) {
    if (err) *err += "'" + path + "': external files are not read here\n";
    return false;
}
bool noFileWrite(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
    if (err) *err += "writing is not allowed\n";
    return false;
}

// tinygltf's messages end in newlines and may hold several lines: one line, trimmed.
std::string oneLine(std::string s) {
    while (!s.empty() && (s.back() == '\n' || s.back() == '\r' || s.back() == ' ')) s.pop_back();
    for (char& c : s)
        if (c == '\n' || c == '\r') c = ' ';
    return s.empty() ? "not a valid glTF file" : s;
}

bool isGlb(std::span<const std::uint8_t> bytes) { return bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0; }

}  // namespace

std::string pointer(const char* collection, int index) { return std::string("/") + collection + "/" + std::to_string(index); }

void fail(const std::string& source, const std::string& where, const std::string& what) {
    throw InputError(source, 0, where.empty() ? what : where + ": " + what);
}

Document parseDocument(std::span<const std::uint8_t> bytes, const std::string& source, const std::string& baseDir,
                       bool allowExternalFiles) {
    if (bytes.empty()) throw InputError(source, 0, "the file is empty");
    if (bytes.size() > std::numeric_limits<unsigned int>::max())
        throw InputError(source, 0, "the file is over 4 GB, more than glTF allows");
    Document doc;
    doc.source = source;
    doc.binary = isGlb(bytes);
    tinygltf::TinyGLTF loader;
    loader.SetImageLoader(keepEncoded, &doc.model);
    if (!allowExternalFiles) loader.SetFsCallbacks({noFileExists, sameName, noFileRead, noFileWrite, nullptr});
    std::string err, warn;
    const auto size = static_cast<unsigned int>(bytes.size());
    const bool ok = doc.binary
                        ? loader.LoadBinaryFromMemory(&doc.model, &err, &warn, bytes.data(), size, baseDir)
                        : loader.LoadASCIIFromString(&doc.model, &err, &warn, reinterpret_cast<const char*>(bytes.data()),
                                                     size, baseDir);
    // tinygltf also puts complaints in `err` that do not stop it (a skin without
    // inverseBindMatrices, which the spec allows): only a failed load is an error.
    if (!ok) throw InputError(source, 0, oneLine(err));

    // Extensions that change what the data means cannot be skipped (the file says so).
    const tinygltf::Model& m = doc.model;
    for (std::size_t i = 0; i < m.extensionsRequired.size(); ++i) {
        const std::string& ext = m.extensionsRequired[i];
        if (ext == "KHR_mesh_quantization" || ext == "KHR_texture_transform" || ext.rfind("KHR_materials_", 0) == 0)
            continue;  // quantized attributes read like any others; material extras only change the look
        fail(source, "/extensionsRequired/" + std::to_string(i),
             ext + " is required by the file but not supported (export without it, e.g. without mesh compression)");
    }
    return doc;
}

Document readDocument(const std::string& path) {
    const MappedFile file(path);
    const std::string dir = std::filesystem::path(path).parent_path().string();
    return parseDocument(file.bytes(), path, dir.empty() ? "." : dir, true);
}

}  // namespace marionette::gltf
