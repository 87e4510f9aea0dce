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
    // skinning a character with those positions would. Exactly for the methods whose data
    // is the weights alone (LBS, DQS); a method that precomputes from the rest shape (CoR's
    // centers, delta mush's smoothing) keeps its data and moves each offset by its own
    // per-vertex transform, which is close to that for a small correction and, above all,
    // affine per vertex: the response to offsets a + b is the sum of the responses.
    const CharacterPtr c = makeBuiltinCharacter("humanoid");
    auto moved = std::make_shared<Character>(*c);
    for (Vec3& p : moved->mesh.positions) p += Vec3(0.01f, 0.02f * p.y(), -0.03f);
    Instance posed(c);
    for (int j = 0; j < c->skeleton.size(); ++j) posed.setJointTransform(j, 0.1f, -0.2f, 0.15f);
    const std::size_t n = c->mesh.positions.size();
    for (const SkinningMethod* m : skinningMethods()) {
        const bool fromWeightsAlone = std::string(m->id) == "lbs" || std::string(m->id) == "dqs";
        std::vector<Vec3> viaSpan(n), viaCharacter, plain(n), twice(n), half(n);
        m->skin({*c, posed.skinTransforms(), moved->mesh.positions}, {viaSpan, {}}, {});
        skinCharacter(*m, *moved, posed.skinTransforms(), viaCharacter);
        m->skin({*c, posed.skinTransforms(), c->mesh.positions}, {plain, {}}, {});
        std::vector<Vec3> halfway(n), doubled(n);
        for (std::size_t v = 0; v < n; ++v) {
            const Vec3 offset = moved->mesh.positions[v] - c->mesh.positions[v];
            halfway[v] = c->mesh.positions[v] + 0.5f * offset;
            doubled[v] = c->mesh.positions[v] + 2.0f * offset;
        }
        m->skin({*c, posed.skinTransforms(), halfway}, {half, {}}, {});
        m->skin({*c, posed.skinTransforms(), doubled}, {twice, {}}, {});
        for (std::size_t v = 0; v < n; ++v) {
            const float shift = (moved->mesh.positions[v] - c->mesh.positions[v]).norm();
            if (fromWeightsAlone) ASSERT_TRUE(viaSpan[v].isApprox(viaCharacter[v], 1e-4f)) << m->id << " vertex " << v;
            else ASSERT_LE((viaSpan[v] - viaCharacter[v]).norm(), 0.25f * shift) << m->id << " vertex " << v;
            // Affine in the offset: the responses to 1/2, 1 and 2 times it line up.
            ASSERT_LE((viaSpan[v] - plain[v] - 2.0f * (half[v] - plain[v])).norm(), 1e-5f) << m->id << " vertex " << v;
            ASSERT_LE((twice[v] - plain[v] - 2.0f * (viaSpan[v] - plain[v])).norm(), 1e-5f) << m->id << " vertex " << v;
        }
    }
}
