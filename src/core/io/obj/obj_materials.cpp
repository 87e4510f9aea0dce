#include "core/io/obj/obj_materials.hpp"

#include <algorithm>
#include <filesystem>

#include "core/io/file_text.hpp"
#include "core/io/image_file.hpp"
#include "core/io/text_scanner.hpp"

namespace marionette {

std::map<std::string, MtlMaterial> parseMtl(std::string_view text, const std::string& source) {
    TextScanner in(text, source);
    std::map<std::string, MtlMaterial> out;
    MtlMaterial* current = nullptr;
    while (in.nextLine()) {
        const auto& f = in.fields();
        if (f.empty()) continue;
        if (f[0] == "newmtl") {
            if (f.size() < 2) in.fail("newmtl needs a name");
            current = &out[std::string(f[1])];
        } else if (f[0] == "Kd" || f[0] == "map_Kd") {
            if (!current) in.fail(std::string(f[0]) + " before the first newmtl");
            if (f[0] == "Kd") {
                if (f.size() != 4) in.fail("expected 'Kd r g b'");
                for (int c = 0; c < 3; ++c)
                    current->color[c] = std::clamp(in.parseFloat(f[std::size_t(c) + 1], "color component"), 0.0f, 1.0f);
            } else {
                if (f.size() < 2) in.fail("map_Kd needs a file name");
                current->texture = std::string(f.back());  // after options such as -s 1 1 1
            }
        }
    }
    return out;
}

ObjWithMaterials readObjWithMaterials(const std::string& path) {
    ObjContents obj = [&] {
        const FileText file(path);
        return parseObjContents(file.text(), path);
    }();
    ObjWithMaterials out;
    out.mesh = std::move(obj.mesh);
    if (obj.materialNames.empty()) return out;
    const std::filesystem::path dir = std::filesystem::path(path).parent_path();
    std::map<std::string, MtlMaterial> library;
    std::vector<std::string> libraryFiles;
    for (const std::string& name : obj.libraries) {
        const std::string file = (dir / name).string();
        try {
            for (auto& [n, m] : parseMtl(readTextFile(file), file)) library.emplace(n, m);
            libraryFiles.push_back(file);
        } catch (const InputError& e) {
            out.warnings.push_back(std::string(e.what()) + " (its materials are drawn in the plain color)");
        }
    }
    std::map<std::string, std::shared_ptr<const TextureImage>> images;
    for (const std::string& name : obj.materialNames) {
        Material m;
        m.name = name;
        const auto found = library.find(name);
        if (found == library.end()) {
            if (!libraryFiles.empty()) out.warnings.push_back(path + ": material '" + name + "' is in none of its libraries");
            m.baseColor = Vec4::Ones();
        } else {
            m.baseColor = found->second.color;
            if (!found->second.texture.empty()) {
                const std::string file = (dir / found->second.texture).string();
                auto image = images.find(file);
                if (image == images.end()) {
                    std::shared_ptr<const TextureImage> decoded;
                    try {
                        decoded = readImageFile(file);
                    } catch (const InputError& e) {
                        out.warnings.push_back(std::string(e.what()) + " (material '" + name + "' shows its color only)");
                    }
                    image = images.emplace(file, std::move(decoded)).first;
                }
                m.baseColorTexture = image->second;
            }
        }
        out.materials.push_back(std::move(m));
    }
    return out;
}

}  // namespace marionette
