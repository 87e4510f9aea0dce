// The interactive side of mesh IK: a session as the viewer's tool drives it (handles made of
// vertex groups, drags, freezing, undo handing the mesh back), and vertex picking on screen.
#include "core/meshik/meshik_session.hpp"

#include <gtest/gtest.h>

#include "core/meshik/vertex_picking.hpp"
#include "meshik_scenes.hpp"
#include "test_support.hpp"

using namespace marionette;
using namespace marionette::meshik;
using namespace meshik_scenes;

namespace {

struct BarSession {
    CharacterPtr character = bar(24, 12);
    MeshIkSession session{character->mesh.positions, character->mesh.triangles};
    std::vector<int> bottom, top, middle;
    BarSession() {
        for (int v = 0; v < character->mesh.vertexCount(); ++v) {
            const float y = character->mesh.positions[v].y();
            if (y < 0.2f) bottom.push_back(v);
            if (y > 2.8f) top.push_back(v);
            if (y > 1.2f && y < 1.8f) middle.push_back(v);
        }
        for (const auto& e : examplesFromPoses(character,
                                               std::vector<Pose>{Pose::rest(character->skeleton),
                                                                 barPose(*character, 0.8f), barPose(*character, -0.8f)},
                                               {"rest", "left", "right"}, method("lbs")))
            session.addExample(e);
    }
};

float maxMove(const std::vector<Vec3>& a, const std::vector<Vec3>& b, const std::vector<int>& vertices) {
    float d = 0.0f;
    for (int v : vertices) d = std::max(d, (a[v] - b[v]).norm());
    return d;
}

}  // namespace

TEST(MeshIkSession, ADragMovesTheHandleAndReusesTheFactor) {
    BarSession s;
    s.session.addHandle(s.bottom);
    const int tipVertex = s.character->mesh.vertexCount() - 1;  // the top pole
    const int tip = s.session.addHandle({tipVertex});
    const std::vector<Vec3> before = s.session.mesh();
    s.session.beginDrag(tip);
    for (int frame = 1; frame <= 10; ++frame) s.session.dragTo(Vec3(0.1f * frame, -0.03f * frame, 0));
    const SolveReport r = s.session.endDrag();
    const std::vector<Vec3>& after = s.session.mesh();
    EXPECT_LT((after[tipVertex] - before[tipVertex] - Vec3(1.0f, -0.3f, 0)).norm(), 1e-5f);
    EXPECT_LT(maxMove(after, before, s.bottom), 1e-6f);
    EXPECT_GT(maxMove(after, before, s.middle), 0.2f);
    EXPECT_EQ(s.session.factorizations(), 1);
    EXPECT_EQ(s.session.spaceBuilds(), 1);
    EXPECT_EQ(s.session.weights().size(), 3u);
    // Towards "right": +0.8 about z ("left") bends the top towards -x, the drag went to +x.
    EXPECT_GT(s.session.weights()[2], 0.2);
    EXPECT_GT(s.session.weights()[2], s.session.weights()[1]);
    EXPECT_TRUE(std::isfinite(r.residual));
}

TEST(MeshIkSession, TheMeshHandedBackIsWhereTheNextDragStarts) {
    BarSession s;
    s.session.addHandle(s.bottom);
    const int tip = s.session.addHandle(s.top);
    const std::vector<Vec3> rest = s.session.mesh();
    s.session.beginDrag(tip);
    s.session.dragTo(Vec3(0.8f, 0, 0));
    s.session.endDrag();
    s.session.setMesh(rest);  // what an undo shows
    s.session.beginDrag(tip);
    s.session.dragTo(Vec3(0, 0, 0.5f));
    s.session.endDrag();
    for (int v : s.top) EXPECT_LT((s.session.mesh()[v] - rest[v] - Vec3(0, 0, 0.5f)).norm(), 1e-5f);
    EXPECT_EQ(s.session.factorizations(), 2);  // the pins were re-placed once
}

TEST(MeshIkSession, AFrozenRegionHoldsDuringADrag) {
    BarSession s;
    s.session.addHandle(s.bottom);
    const int tip = s.session.addHandle(s.top);
    s.session.freeze(s.middle);
    EXPECT_EQ(s.session.frozenCount(), static_cast<int>(s.middle.size()));
    const std::vector<Vec3> before = s.session.mesh();
    s.session.beginDrag(tip);
    s.session.dragTo(Vec3(-0.7f, 0, 0.2f));
    s.session.endDrag();
    EXPECT_LT(maxMove(s.session.mesh(), before, s.middle), 1e-6f);
    s.session.unfreezeAll();
    EXPECT_EQ(s.session.frozenCount(), 0);
}

TEST(MeshIkSession, HandlesAndTheFrozenSetNeverOverlap) {
    BarSession s;
    const int a = s.session.addHandle({1, 2, 3});
    s.session.addHandle({3, 4});  // takes 3 from the first
    EXPECT_EQ(s.session.handles()[a], (std::vector<int>{1, 2}));
    EXPECT_EQ(s.session.handleOf(3), 1);
    s.session.freeze(std::vector<int>{1, 2, 9});  // the first handle is emptied, so it goes
    EXPECT_EQ(s.session.handles().size(), 1u);
    EXPECT_TRUE(s.session.frozen(1));
    EXPECT_EQ(s.session.handleOf(1), -1);
    s.session.addHandle({9});  // unfreezes 9
    EXPECT_FALSE(s.session.frozen(9));
    EXPECT_EQ(s.session.frozenCount(), 2);
    EXPECT_EQ(s.session.addHandle({}), -1);
}

TEST(MeshIkSession, WithNoExampleTheRestIsTheOnlyOne) {
    const CharacterPtr c = bar(12, 8);
    MeshIkSession session(c->mesh.positions, c->mesh.triangles);
    EXPECT_EQ(session.spaceNames(), (std::vector<std::string>{"rest"}));
    const int tip = session.addHandle({c->mesh.vertexCount() - 1});
    session.addHandle({0});
    session.beginDrag(tip);
    const SolveReport r = session.dragTo(Vec3(0.3f, 0, 0));
    EXPECT_EQ(r.iterations, 0);  // one example: the linear solve
    EXPECT_EQ(session.weights(), (std::vector<double>{1.0}));
    EXPECT_THROW(session.addExample({"short", {Vec3::Zero()}}), std::invalid_argument);
}

TEST(VertexPicking, TheNearestSeenVertexWins) {
    // A bar seen from +z: screen = (x, -y) * 100. Front and back vertices share screen points;
    // only the front ones (z > 0) are seen.
    const CharacterPtr c = bar(12, 8);
    const auto& p = c->mesh.positions;
    std::vector<std::optional<Vec2>> screen;
    for (const Vec3& v : p) screen.emplace_back(Vec2(100.0f * v.x(), -100.0f * v.y()));
    const VertexPicker picker(p, c->mesh.triangles, screen, Vec3(0, 1.5f, 20));
    for (int v = 0; v < c->mesh.vertexCount(); ++v) {
        // The round caps blur front and back, and the silhouette (z = 0) is either.
        if (p[v].y() < 0.5f || p[v].y() > 2.5f || std::abs(p[v].z()) < 0.05f) continue;
        EXPECT_EQ(picker.seen(v), p[v].z() > 0.0f) << v << " at z " << p[v].z();
    }
    const int picked = picker.nearest(Vec2(0, -150), 60.0f);
    ASSERT_GE(picked, 0);
    EXPECT_GT(p[picked].z(), 0.0f);
    EXPECT_EQ(picker.nearest(Vec2(1000, 1000), 5.0f), -1);
    const std::vector<int> box = picker.inside(boxThrough(Vec2(-40, -220), Vec2(40, -80)));
    ASSERT_FALSE(box.empty());
    for (int v : box) {
        EXPECT_GT(p[v].z(), -1e-3f);  // the front, and the silhouette
        EXPECT_TRUE(p[v].y() >= 0.8f && p[v].y() <= 2.2f && std::abs(p[v].x()) <= 0.4f);
    }
}
