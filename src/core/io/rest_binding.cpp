#include "core/io/rest_binding.hpp"

#include "core/scene/instance.hpp"
#include "core/skinning/skinning_method.hpp"

namespace marionette {

bool isBoundAtRest(const Character& c, float tolerance) {
    for (int j = 0; j < c.skeleton.size(); ++j) {
        const Mat4 a = (c.skeleton.restWorld(j) * c.inverseBinds[std::size_t(j)]).matrix();
        if (!a.isIdentity(tolerance)) return false;
    }
    return true;
}

CharacterPtr boundAtRest(const CharacterPtr& c) {
    if (isBoundAtRest(*c)) return c;
    auto out = std::make_shared<Character>(*c);
    out->derived = {};
    if (c->hasMesh()) {
        Instance rest(c);
        rest.method = findSkinningMethod("lbs");
        if (!rest.method) rest.method = &defaultSkinningMethod();
        out->mesh.positions = rest.positions();
    }
    out->inverseBinds = inverseBindsFromRest(out->skeleton);
    return out;
}

}  // namespace marionette
