// Textures on screen: a texture's colors where its UVs put them, through per-vertex UVs and
// through UV seams (per-corner UVs split for the GPU), with the CPU and the GPU skinning;
// base color factors; and none of it with the textures switched off.
#include <gtest/gtest.h>

#include "core/builtin/builtin_characters.hpp"
#include "core/scene/scene.hpp"
#include "render/offscreen_context.hpp"
#include "render/renderer.hpp"
#include "render_test_fixture.hpp"
#include "test_scene.hpp"

namespace marionette::render {
namespace {

constexpr int kSize = 160;

// Four quadrants, rows top to bottom: red | green over blue | white.
std::shared_ptr<const TextureImage> quadrants() {
    auto image = std::make_shared<TextureImage>();
    image->width = image->height = 8;
    const std::uint8_t colors[4][3] = {{255, 0, 0}, {0, 255, 0}, {0, 0, 255}, {255, 255, 255}};
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x) {
            const auto* c = colors[(y >= 4) * 2 + (x >= 4)];
            image->rgba.insert(image->rgba.end(), {c[0], c[1], c[2], 255});
        }
    return image;
}

// A square from (-1,-1) to (1,1) in the XY plane, facing +Z, on one joint. perCorner: the
// two triangles have UVs of their own (a seam down the diagonal): the lower right triangle
// shows the texture's left half squeezed, so the quadrants it shows move.
CharacterPtr quad(bool perCorner, const Vec4& factor = Vec4::Ones()) {
    auto c = std::make_shared<Character>();
    c->name = "quad";
    c->skeleton = Skeleton::fromJoints({Joint{"root", -1, {}}});
    c->inverseBinds = inverseBindsFromRest(c->skeleton);
    c->mesh.positions = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
    c->mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
    if (perCorner) {
        // Upper left triangle as the texture is laid out; lower right triangle mirrored left
        // to right (its corners' u reversed), so its right corner shows the left quadrants.
        c->mesh.uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {1, 0}, {0, 0}, {0, 1}};
        c->mesh.uvTriangles = {{4, 5, 6}, {0, 2, 3}};
    } else {
        c->mesh.uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    }
    for (int v = 0; v < 4; ++v) c->weights.addRow({{0u, 1.0f}});
    Material m;
    m.name = "quadrants";
    m.baseColor = factor;
    m.baseColorTexture = quadrants();
    c->materials = {m};
    c->mesh.parts = {MeshPart{"all", 0, 2, 0}};
    validateCharacter(*c, "quad");
    return c;
}

class TextureRender : public RenderTest {
protected:
    static OrbitCamera camera() {
        OrbitCamera camera;
        camera.target = Vec3::Zero();
        camera.distance = 3.5f;
        return camera;
    }
    static ViewOptions bare() {
        ViewOptions o;
        o.showFloor = false;
        o.backgroundTop = o.backgroundBottom = Vec3(0, 0, 0);
        return o;
    }
    Image render(const CharacterPtr& c, const ViewOptions& o) {
        Scene scene;
        scene.instances.emplace_back(c);
        OffscreenFramebuffer fb(kSize, kSize, 1);
        renderer_->draw(scene, camera(), o, {0, 0, kSize, kSize});
        return fb.read();
    }
    // The color at a point of the quad, scaled so its largest channel is 1 (the light's
    // strength drops out; the hue stays).
    static Vec3 hueAt(const Image& image, const Vec3& p) {
        const Vec3 c = test::colorAt(image, test::project(camera(), kSize, kSize, p));
        return c / std::max(c.maxCoeff(), 1e-3f);
    }
    static void expectHue(const Image& image, const Vec3& p, const Vec3& want, const char* what) {
        EXPECT_LT(test::difference(hueAt(image, p), want), 0.12f) << what << ": " << hueAt(image, p).transpose();
    }

};

const Vec3 kRed(1, 0, 0), kGreen(0, 1, 0), kBlue(0, 0, 1), kWhite(1, 1, 1);

TEST_F(TextureRender, TheTexturesColorsWhereItsUvsPutThem) {
    for (SkinningDevice device : {SkinningDevice::Cpu, SkinningDevice::Gpu}) {
        ViewOptions o = bare();
        o.skinningDevice = device;
        const Image image = render(quad(false), o);
        expectHue(image, {-0.5f, 0.5f, 0}, kRed, "top left");
        expectHue(image, {0.5f, 0.5f, 0}, kGreen, "top right");
        expectHue(image, {-0.5f, -0.5f, 0}, kBlue, "bottom left");
        expectHue(image, {0.5f, -0.5f, 0}, kWhite, "bottom right");
    }
}

TEST_F(TextureRender, UvSeamsSplitVerticesForTheGpu) {
    for (SkinningDevice device : {SkinningDevice::Cpu, SkinningDevice::Gpu}) {
        ViewOptions o = bare();
        o.skinningDevice = device;
        const Image image = render(quad(true), o);
        // The upper left triangle as laid out...
        expectHue(image, {-0.6f, 0.6f, 0}, kRed, "upper triangle, top left");
        expectHue(image, {-0.6f, -0.2f, 0}, kBlue, "upper triangle, lower left");
        // ...the lower right one mirrored: its bottom right corner shows the bottom left quadrant.
        expectHue(image, {0.7f, -0.7f, 0}, kBlue, "lower triangle, bottom right");
        expectHue(image, {0.7f, 0.2f, 0}, kRed, "lower triangle, upper right");
    }
}

TEST_F(TextureRender, TheBaseColorFactorTintsTheTexture) {
    const Image image = render(quad(false, Vec4(1, 0, 1, 1)), bare());  // magenta: white becomes magenta, green black
    expectHue(image, {0.5f, -0.5f, 0}, Vec3(1, 0, 1), "white times magenta");
    expectHue(image, {-0.5f, 0.5f, 0}, kRed, "red times magenta");
    const Vec3 green = test::colorAt(image, test::project(camera(), kSize, kSize, {0.5f, 0.5f, 0}));
    EXPECT_LT(green.maxCoeff(), 0.2f) << "green times magenta is dark: " << green.transpose();
}

TEST_F(TextureRender, NoTexturesShowsThePlainColorEverywhere) {
    ViewOptions o = bare();
    o.showTextures = false;
    const Image image = render(quad(false), o);
    const Vec3 plain = o.meshColor / o.meshColor.maxCoeff();
    for (const Vec3& p : {Vec3(-0.5f, 0.5f, 0), Vec3(0.5f, 0.5f, 0), Vec3(-0.5f, -0.5f, 0), Vec3(0.5f, -0.5f, 0)})
        EXPECT_LT(test::difference(hueAt(image, p), plain), 0.12f) << p.transpose() << ": " << hueAt(image, p).transpose();
    // And weight colors replace the material as before.
    o.showTextures = true;
    o.colorMode = ColorMode::InfluenceCount;
    const Image weights = render(quad(false), o);
    EXPECT_GT(test::difference(hueAt(weights, {-0.5f, 0.5f, 0}), kRed), 0.3f);
}

TEST_F(TextureRender, BuiltinsShowTheirClothTexture) {
    // The humanoid's chest: the cloth's two colors alternate around and along the torso.
    const CharacterPtr humanoid = makeBuiltinCharacter("humanoid");
    ASSERT_TRUE(humanoid->mesh.hasUvs());
    ASSERT_EQ(humanoid->materials.size(), 1u);
    Scene scene;
    scene.instances.emplace_back(humanoid);
    OrbitCamera c;
    c.target = Vec3(0, 1.2f, 0);
    c.distance = 1.2f;
    auto picture = [&](bool textures) {
        ViewOptions o = bare();
        o.showTextures = textures;
        OffscreenFramebuffer fb(kSize, kSize, 1);
        renderer_->draw(scene, c, o, {0, 0, kSize, kSize});
        return fb.read();
    };
    // Across the chest, textured: the colors vary far more than the plain clay's shading.
    auto spread = [](const Image& image) {
        float lo = 1, hi = 0;
        for (int x = kSize / 2 - 20; x <= kSize / 2 + 20; ++x) {
            const Vec3 col = image.color(x, kSize / 2);
            lo = std::min(lo, col.z() / std::max(col.x(), 1e-3f));
            hi = std::max(hi, col.z() / std::max(col.x(), 1e-3f));
        }
        return hi - lo;
    };
    const float textured = spread(picture(true)), plain = spread(picture(false));
    EXPECT_GT(textured, 0.2f);
    EXPECT_LT(plain, 0.05f);
}

}  // namespace
}  // namespace marionette::render
