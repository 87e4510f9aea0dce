// The skinning method table: what every entry must do, whatever it is.
#include "core/skinning/skinning_method.hpp"

#include <gtest/gtest.h>

#include <set>

#include "core/builtin/builtin_characters.hpp"
#include "core/scene/instance.hpp"
#include "test_support.hpp"

using namespace marionette;

TEST(MethodTable, IdsAreUniqueAndEveryEntryIsComplete) {
    std::set<std::string> ids;
    for (const SkinningMethod* m : skinningMethods()) {
        EXPECT_TRUE(ids.insert(m->id).second) << m->id;
        EXPECT_NE(std::string(m->label), "") << m->id;
        EXPECT_NE(std::string(m->shortLabel), "") << m->id;
        EXPECT_NE(std::string(m->summary), "") << m->id;
        EXPECT_NE(m->skin, nullptr) << m->id;
        EXPECT_EQ(findSkinningMethod(m->id), m);
    }
    EXPECT_EQ(skinningMethodIds().size(), ids.size());
    EXPECT_STREQ(defaultSkinningMethod().id, "lbs");
    EXPECT_EQ(findSkinningMethod("no such method"), nullptr);
}

TEST(MethodTable, EveryMethodGivesTheRestMeshInTheRestPose) {
    SKIP_WITHOUT_COURSE_DATA();
    for (const CharacterPtr& c : {loadCourseModel(1), makeBuiltinCharacter("dog")}) {
        const float diagonal = 2.0f * boundsOf(c->mesh.positions).radius();
        for (const SkinningMethod* m : skinningMethods()) {
            if (m->prepare) m->prepare(*c);
            Instance instance(c);
            instance.method = m;
            const auto& out = instance.positions();
            float worst = 0;
            for (int v = 0; v < c->mesh.vertexCount(); ++v) worst = std::max(worst, (out[v] - c->mesh.positions[v]).norm());
            EXPECT_LT(worst, 1e-6f * diagonal * 10) << m->id << " on " << c->name;  // float rounding of M_j = T_j B_j^-1
        }
    }
}

TEST(MethodTable, ReplacedRestPositionsActAsThoughTheMeshWereThem) {
    // What pose-space deformation relies on: handing in corrected rest positions gives what
    // skinning a character with those positions would.
    const CharacterPtr c = makeBuiltinCharacter("humanoid");
    auto moved = std::make_shared<Character>(*c);
    for (Vec3& p : moved->mesh.positions) p += Vec3(0.01f, 0.02f * p.y(), -0.03f);
    Instance posed(c);
    for (int j = 0; j < c->skeleton.size(); ++j) posed.setJointTransform(j, 0.1f, -0.2f, 0.15f);
    for (const SkinningMethod* m : skinningMethods()) {
        std::vector<Vec3> viaSpan(c->mesh.positions.size()), viaCharacter;
        m->skin({*c, posed.skinTransforms(), moved->mesh.positions}, {viaSpan, {}}, {});
        skinCharacter(*m, *moved, posed.skinTransforms(), viaCharacter);
        for (std::size_t v = 0; v < viaSpan.size(); ++v)
            ASSERT_TRUE(viaSpan[v].isApprox(viaCharacter[v], 1e-4f)) << m->id << " vertex " << v;
    }
}
