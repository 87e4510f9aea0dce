#include "core/io/model_loader.hpp"

#include <filesystem>
#include <stdexcept>

#include "core/builtin/builtin_characters.hpp"
#include "core/error.hpp"
#include "core/io/attach_reader.hpp"
#include "core/io/obj_reader.hpp"
#include "core/io/skel_reader.hpp"

namespace marionette {

namespace {

bool endsWith(const std::string& s, const std::string& suffix) {
    return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string joinNames(const std::vector<std::string>& names) {
    std::string s;
    for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
    return s;
}

}  // namespace

ModelSource ModelSource::fromArgument(const std::string& model) {
    ModelSource src;
    std::string prefix = model;
    for (const char* ext : {".skel", ".obj", ".attach"})
        if (endsWith(prefix, ext)) prefix.resize(prefix.size() - std::string(ext).size());
    if (!std::filesystem::exists(prefix + ".skel") && isBuiltinCharacter(model)) {
        src.builtin = model;
    } else {
        src.prefix = prefix;
    }
    return src;
}

std::string ModelSource::describe() const {
    if (!builtin.empty()) return "built-in " + builtin;
    if (!prefix.empty()) return prefix;
    return skel;
}

CharacterPtr loadCharacter(const ModelSource& src) {
    if (!src.builtin.empty()) return makeBuiltinCharacter(src.builtin);

    const std::string skelPath = !src.skel.empty() ? src.skel : src.prefix + ".skel";
    const std::string meshPath = !src.mesh.empty() ? src.mesh : src.prefix + ".obj";
    const std::string weightsPath = !src.weights.empty() ? src.weights : src.prefix + ".attach";
    if (src.prefix.empty() && (src.skel.empty() || src.mesh.empty() || src.weights.empty()))
        throw std::invalid_argument("give a MODEL, or all three of --skel, --mesh and --weights");
    if (!src.prefix.empty() && src.skel.empty() && !std::filesystem::exists(skelPath))
        throw std::invalid_argument("no model '" + src.prefix + "': there is no " + skelPath +
                                    " and no built-in character of that name (built-ins: " +
                                    joinNames(builtinCharacterNames()) + ")");

    auto c = std::make_shared<Character>();
    c->name = std::filesystem::path(src.prefix.empty() ? skelPath : src.prefix).stem().string();
    c->skeleton = readSkel(skelPath);
    c->mesh = readObj(meshPath);
    c->weights = readAttach(weightsPath, c->skeleton.size(), c->mesh.vertexCount());

    int negative = 0;
    for (float w : c->weights.weights) negative += w < 0.0f;
    if (negative > 0)
        c->warnings.push_back(weightsPath + ": " + std::to_string(negative) + " negative weights");
    if (!src.rawWeights) {
        const NormalizeReport r = normalizeRows(c->weights, static_cast<std::uint32_t>(c->skeleton.root()));
        if (r.zeroRows > 0)
            c->warnings.push_back(weightsPath + ":" + std::to_string(r.firstZeroRow + 1) + ": " +
                                  std::to_string(r.zeroRows) +
                                  " vertices have no weight; they follow the root joint rigidly");
    }
    validateCharacter(*c, weightsPath);
    return c;
}

}  // namespace marionette
