#include "core/io/gltf/gltf_materials.hpp"

#include <cmath>
#include <map>

#include "core/error.hpp"
#include "core/io/image_file.hpp"

namespace marionette::gltf {

namespace {

std::shared_ptr<const TextureImage> decodeTexture(const Document& doc, int texture, std::string& why) {
    const tinygltf::Model& m = doc.model;
    if (texture < 0 || texture >= int(m.textures.size())) {
        why = doc.source + ": texture " + std::to_string(texture) + " does not exist";
        return nullptr;
    }
    const int source = m.textures[std::size_t(texture)].source;
    if (source < 0 || source >= int(m.images.size())) {
        why = doc.source + ": " + pointer("textures", texture) + " has no image that Marionette reads (an extension's format?)";
        return nullptr;
    }
    const tinygltf::Image& image = m.images[std::size_t(source)];
    const std::string at = doc.source + ": " + pointer("images", source);
    if (image.image.empty()) {
        why = at + ": no image data";
        return nullptr;
    }
    try {
        return decodeImage(image.image, at);
    } catch (const InputError& e) {
        why = e.what();
        return nullptr;
    }
}

}  // namespace

int baseColorUvSet(const Document& doc, int material) {
    if (material < 0 || material >= int(doc.model.materials.size())) return 0;
    const auto& info = doc.model.materials[std::size_t(material)].pbrMetallicRoughness.baseColorTexture;
    return info.index >= 0 ? std::max(info.texCoord, 0) : 0;
}

std::vector<Material> readMaterials(const Document& doc, std::vector<std::string>& warnings) {
    const tinygltf::Model& m = doc.model;
    std::vector<Material> out;
    std::map<int, std::shared_ptr<const TextureImage>> decoded;  // per texture index
    for (std::size_t i = 0; i < m.materials.size(); ++i) {
        const tinygltf::Material& src = m.materials[i];
        const std::string at = pointer("materials", int(i));
        Material mat;
        mat.name = src.name.empty() ? "material " + std::to_string(i) : src.name;
        const auto& factor = src.pbrMetallicRoughness.baseColorFactor;
        if (factor.size() == 4) {
            for (int c = 0; c < 4; ++c) {
                const double v = factor[std::size_t(c)];
                if (!std::isfinite(v)) fail(doc.source, at + "/pbrMetallicRoughness/baseColorFactor", "holds a number that is not finite");
                mat.baseColor[c] = static_cast<float>(std::clamp(v, 0.0, 1.0));
            }
        }
        const auto& info = src.pbrMetallicRoughness.baseColorTexture;
        if (info.index >= 0) {
            mat.uvSet = std::max(info.texCoord, 0);
            auto found = decoded.find(info.index);
            if (found == decoded.end()) {
                std::string why;
                auto image = decodeTexture(doc, info.index, why);
                if (!image) warnings.push_back(why + " (material '" + mat.name + "' shows its color only)");
                found = decoded.emplace(info.index, std::move(image)).first;
            }
            mat.baseColorTexture = found->second;
        }
        out.push_back(std::move(mat));
    }
    return out;
}

}  // namespace marionette::gltf
