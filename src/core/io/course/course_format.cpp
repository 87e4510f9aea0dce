#include "core/io/course/course_format.hpp"

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "core/error.hpp"
#include "core/io/course/attach_reader.hpp"
#include "core/io/course/course_writer.hpp"
#include "core/io/course/skel_reader.hpp"
#include "core/io/obj/obj_materials.hpp"

namespace marionette {

namespace {

bool endsWith(const std::string& s, const std::string& suffix) {
    return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// P for P, P.skel, P.obj or P.attach.
std::string prefixOf(const std::string& model) {
    for (const char* ext : {".skel", ".obj", ".attach"})
        if (endsWith(model, ext)) return model.substr(0, model.size() - std::string(ext).size());
    return model;
}

Asset readCourse(const AssetSpec& spec) {
    const std::string prefix = spec.model.empty() ? "" : prefixOf(spec.model);
    const std::string skelPath = !spec.skel.empty() ? spec.skel : prefix + ".skel";
    if (spec.skel.empty() && !prefix.empty() && !std::filesystem::exists(skelPath))
        throw std::invalid_argument("no model '" + spec.model + "': there is no " + skelPath);
    if (skelPath.empty() || (prefix.empty() && spec.skel.empty()))
        throw std::invalid_argument("a course character needs a .skel: give MODEL or --skel");
    // Without a prefix, only the files named are read: --skel alone is a skeleton.
    const std::string meshPath = !spec.mesh.empty() ? spec.mesh : prefix.empty() ? "" : prefix + ".obj";
    std::string weightsPath = !spec.weights.empty() ? spec.weights : prefix.empty() ? "" : prefix + ".attach";
    if (!meshPath.empty() && weightsPath.empty() && !spec.weightsOptional)
        throw std::invalid_argument("--mesh needs --weights too (or give a MODEL prefix)");

    auto c = std::make_shared<Character>();
    c->name = std::filesystem::path(prefix.empty() ? skelPath : prefix).stem().string();
    c->sources = {skelPath, meshPath, weightsPath};
    c->skeleton = readSkel(skelPath);
    c->inverseBinds = inverseBindsFromRest(c->skeleton);
    const auto root = static_cast<std::uint32_t>(c->skeleton.root());
    if (!meshPath.empty()) {
        ObjWithMaterials obj = readObjWithMaterials(meshPath);
        c->mesh = std::move(obj.mesh);
        c->materials = std::move(obj.materials);
        c->warnings.insert(c->warnings.end(), obj.warnings.begin(), obj.warnings.end());
        const bool haveWeights = !spec.weights.empty() || (!weightsPath.empty() && (!spec.weightsOptional || std::filesystem::exists(weightsPath)));
        if (haveWeights) {
            c->weights = readAttach(weightsPath, c->skeleton.size(), c->mesh.vertexCount(), skelPath, meshPath);
            int negative = 0;
            for (float w : c->weights.weights) negative += w < 0.0f;
            if (negative > 0) c->warnings.push_back(weightsPath + ": " + std::to_string(negative) + " negative weights");
        } else {
            // Only when the caller said weights may be missing (`weights` makes its own).
            c->weights = SkinWeights();
            for (int v = 0; v < c->mesh.vertexCount(); ++v) c->weights.addRow({{root, 1.0f}});
            weightsPath = meshPath;
            c->sources.weights = "no weights file (" + prefix + ".attach)";
        }
        if (!spec.rawWeights) {
            const NormalizeReport r = normalizeRows(c->weights, root);
            if (r.zeroRows > 0)
                c->warnings.push_back(weightsPath + ":" + std::to_string(r.firstZeroRow + 1) + ": " +
                                      std::to_string(r.zeroRows) +
                                      " vertices have no weight; they follow the root joint rigidly");
        }
    }
    validateCharacter(*c, weightsPath.empty() ? skelPath : weightsPath);

    Asset asset;
    asset.source = prefix.empty() ? skelPath : prefix;
    asset.characters.push_back(std::move(c));
    return asset;
}

}  // namespace

AssetFormat courseFormat() {
    return {
        "course",
        "course files: a prefix P (P.skel, P.obj, P.attach) or one of them",
        {".skel", ".attach"},
        [](const AssetSpec& spec) {
            return !spec.model.empty() && std::filesystem::exists(prefixOf(spec.model) + ".skel");
        },
        readCourse,
    };
}

AssetWriter courseWriter() {
    return {
        "course",
        "course files: a prefix P for P.skel, P.obj and P.attach (rest rotations baked into translations, or refused)",
        {},
        [](const Asset& asset, const std::string& prefix, const AssetWriterOptions& options) {
            const int i = std::max(options.character, 0);
            if (i >= static_cast<int>(asset.characters.size()))
                throw std::invalid_argument(asset.source + ": no character " + std::to_string(i));
            std::vector<std::string> notes;
            writeCourseFiles(*asset.characters[std::size_t(i)], prefix, notes);
            if (options.notes) options.notes->insert(options.notes->end(), notes.begin(), notes.end());
        },
    };
}

}  // namespace marionette
