#include "render/renderer.hpp"

#include <cmath>
#include <epoxy/gl.h>
#include <map>
#include <stdexcept>

#include "core/rig/mesh.hpp"
#include "core/scene/scene_bounds.hpp"
#include "render/character_buffers.hpp"
#include "render/floor_stage.hpp"
#include "render/gl_program.hpp"
#include "render/gpu_skinning.hpp"
#include "render/primitives.hpp"
#include "render/shaders.hpp"
#include "render/skeleton_geometry.hpp"
#include "render/texture_cache.hpp"
#include "render/weight_colors.hpp"

namespace marionette::render {

namespace {
const Vec3 kJointColor{0.55f, 0.75f, 0.95f};
const Vec3 kBoneColor{0.85f, 0.85f, 0.80f};
const Vec3 kSelectedColor{1.00f, 0.60f, 0.15f};

// The normal matrix of a model-view: the inverse transpose of its linear part.
Mat3 normalMatrix(const Mat4& modelView) { return modelView.topLeftCorner<3, 3>().inverse().transpose(); }

// The key light in a view's space: towards the light, unit length. In the floor's mirror
// pass the view holds the mirror too, so the reflection is lit as what it reflects.
Vec3 lightInView(const Mat4& view, const ViewOptions& options) {
    return (view.topLeftCorner<3, 3>() * -options.keyLightDirection).normalized();
}

// Depth only: the shadow map's pass through the mesh's vertex shader (skinning and all).
const char* const kDepthFragment = "#version 330 core\nvoid main() {}\n";
}  // namespace

struct Renderer::Impl {
    GlProgram mesh{"mesh", {shaders::kMeshVertex, nullptr, shaders::kLitFragment, {}}};
    GlProgram feedback{"skinning feedback", {shaders::kMeshVertex, nullptr, nullptr, {"vWorldPosition"}}};
    GlProgram depth{"shadow depth", {shaders::kMeshVertex, nullptr, kDepthFragment, {}}};
    GlProgram solid{"solid", {shaders::kSolidVertex, nullptr, shaders::kLitFragment, {}}};
    GlProgram lines{"lines", {shaders::kLineVertex, nullptr, shaders::kLineFragment, {}}};
    GlProgram background{"background", {shaders::kBackgroundVertex, nullptr, shaders::kBackgroundFragment, {}}};
    GpuPrimitive cube{unitCube()};
    GpuPrimitive sphere{unitSphere()};
    FloorStage floor;
    TextureCache textures;
    unsigned emptyVao = 0;

    // GPU buffers per character, kept while the character lives; the weak pointer tells a
    // character that died from a new one that happens to get the same address.
    struct Entry {
        std::weak_ptr<const Character> owner;
        std::unique_ptr<CharacterBuffers> buffers;
    };
    std::map<const Character*, Entry> cache;
    std::vector<char> drawnJoint_;  // drawSkeleton's scratch: which joints it draws
    std::vector<int> anchor_;       // and each joint's nearest drawn ancestor

    Impl() {
        glGenVertexArrays(1, &emptyVao);
        for (GlProgram* p : {&mesh, &feedback, &depth}) {
            p->use();
            p->set("uInfluenceJoints", int(kUnitJoints));
            p->set("uInfluenceWeights", int(kUnitWeights));
            p->set("uJointData", int(kUnitJointData));
        }
        mesh.use();
        mesh.set("uBaseColorTexture", int(kUnitBaseColor));
    }
    ~Impl() {
        glDeleteVertexArrays(1, &emptyVao);
        glDeleteRenderbuffers(1, &feedbackColor);
        glDeleteFramebuffers(1, &feedbackFbo);
    }

    unsigned feedbackFbo = 0, feedbackColor = 0;
    unsigned feedbackFramebuffer() {
        if (feedbackFbo == 0) {
            glGenFramebuffers(1, &feedbackFbo);
            glBindFramebuffer(GL_DRAW_FRAMEBUFFER, feedbackFbo);
            glGenRenderbuffers(1, &feedbackColor);
            glBindRenderbuffer(GL_RENDERBUFFER, feedbackColor);
            glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, 1, 1);
            glFramebufferRenderbuffer(GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, feedbackColor);
        }
        return feedbackFbo;
    }

    CharacterBuffers& buffersFor(const Instance& instance) {
        for (auto it = cache.begin(); it != cache.end();)
            it = it->second.owner.expired() ? cache.erase(it) : std::next(it);
        const CharacterPtr& owner = instance.characterPtr();
        Entry& entry = cache[owner.get()];
        if (!entry.buffers) {
            entry.owner = owner;
            entry.buffers = std::make_unique<CharacterBuffers>(*owner);
        }
        return *entry.buffers;
    }

    // Feeds the mesh to the vertex shader: skinned on the GPU (only the joint data is
    // uploaded) when asked and the method has a GPU variant, else skinned on the CPU (the
    // instance's cached result uploaded). Returns the uSkinning value the shader needs.
    int prepareMesh(const Instance& instance, CharacterBuffers& buffers, const SkinningMethod& method,
                    SkinningDevice device, bool wantNormals) {
        const GpuSkinningVariant* gpu = findGpuSkinningVariant(method.gpuVariant);
        // Pose-space correctives change the rest mesh per pose: those skin on the CPU.
        if (device == SkinningDevice::Gpu && gpu && buffers.gpuSkinnable() && !instance.correctives()) {
            buffers.useRestPositions(instance.character(), instance.skinTransforms(), *gpu);
            return gpu->shaderMode;
        }
        buffers.useSkinnedPositions(instance.positions(method), wantNormals ? &instance.vertexNormals(method) : nullptr);
        return 0;
    }

    void drawBackground(const ViewOptions& options) {
        glDisable(GL_DEPTH_TEST);
        glDepthMask(GL_FALSE);
        background.use();
        background.set("uTop", options.backgroundTop);
        background.set("uBottom", options.backgroundBottom);
        glBindVertexArray(emptyVao);
        glDrawArrays(GL_TRIANGLES, 0, 3);
        glDepthMask(GL_TRUE);
        glEnable(GL_DEPTH_TEST);
    }

    void drawMesh(const Instance& instance, int index, const Mat4& view, const Mat4& viewProjection,
                  const ViewOptions& options, GlProgram& program) {
        const Character& c = instance.character();
        if (c.mesh.triangleCount() == 0) return;
        CharacterBuffers& buffers = buffersFor(instance);
        const SkinningMethod& method = options.methodFor(instance);
        const int skinning = prepareMesh(instance, buffers, method, options.skinningDevice,
                                         options.shading == Shading::Smooth);
        const ColorModeInfo& mode = colorModeInfo(options.colorMode);
        const std::span<const Vec3> posed =
            mode.dependsOnPose ? std::span<const Vec3>(instance.positions(method)) : std::span<const Vec3>();
        buffers.useColors(mode, {c, posed, options.effectiveHeatJoint(index), instance.color.value_or(options.meshColor)},
                          instance.poseRevision(), posed.data());  // the skinned mesh: one per instance and method
        program.use();
        program.set("uViewProjection", viewProjection);
        program.set("uView", view);
        program.set("uModel", Mat4(instance.worldMatrix().matrix()));
        program.set("uSkinning", skinning);
        program.set("uFlat", options.shading == Shading::Flat ? 1 : 0);
        program.set("uLightDirection", lightInView(view, options));
        buffers.bindTextures();
        // Part by part: with textures shown and plain colors, each part in its material.
        // An instance given a color of its own (the Scene tool) wears it over its materials.
        const bool materials = options.showTextures && options.colorMode == ColorMode::Plain && !instance.color;
        for (const DrawRange& range : buffers.ranges()) {
            const bool own = materials && range.material >= 0 && range.material < int(c.materials.size());
            program.set("uMaterial", own ? 1 : 0);
            if (own) {
                const Material& m = c.materials[std::size_t(range.material)];
                program.set("uBaseColor", m.baseColor);
                const unsigned texture = c.mesh.hasUvs() ? textures.textureFor(m.baseColorTexture) : 0;
                program.set("uTextured", texture ? 1 : 0);
                if (texture) {
                    glActiveTexture(GLenum(GL_TEXTURE0 + kUnitBaseColor));
                    glBindTexture(GL_TEXTURE_2D, texture);
                    glActiveTexture(GL_TEXTURE0);
                }
            }
            buffers.drawRange(range);
        }
    }

    void drawSolid(const GpuPrimitive& shape, const Mat4& modelView, const Vec3& color) {
        solid.set("uModelView", modelView);
        solid.set("uNormalMatrix", normalMatrix(modelView));
        solid.set("uColor", color);
        shape.draw();
    }

    // The assignment's skeleton view: at each joint a sphere, and a box along each bone to
    // a child, in the joint's frame. The frames are the instance's forward kinematics (which
    // walked the hierarchy with the matrix stack), placed in the world.
    void drawSkeleton(const Instance& instance, int index, const Mat4& view, const Mat4& projection,
                      const ViewOptions& options) {
        const Skeleton& skeleton = instance.character().skeleton;
        if (skeleton.empty()) return;
        SkeletonSizes sizes = skeletonSizes(skeleton);
        if (options.jointRadius > 0) sizes.jointRadius = options.jointRadius;
        if (options.boneHalfWidth > 0) sizes.boneHalfWidth = options.boneHalfWidth;
        const bool hueJoints = colorModeInfo(options.colorMode).jointHues;
        const int heatJoint = options.colorMode == ColorMode::WeightHeat ? options.effectiveHeatJoint(index) : -1;

        solid.use();
        solid.set("uProjection", projection);
        solid.set("uLightDirection", lightInView(view, options));
        solid.set("uFlat", 0);
        const Mat4 placedView = view * instance.worldMatrix().matrix();
        const AffineList& world = instance.jointWorld();
        const Pose& pose = instance.pose();
        // A long chain of joints much closer together than a sphere's radius (a 200,000-joint
        // chain, a densely sampled curve) would cost a sphere and a box per joint, each
        // almost all inside its neighbours: 400,000 draws, minutes a frame under llvmpipe.
        // Such a joint is left out (never an end, a branch, a selected joint, or one at its
        // parent's very place), and one box spans from the last joint drawn to the next.
        const int n = skeleton.size();
        drawnJoint_.assign(std::size_t(n), 1);
        anchor_.assign(std::size_t(n), -1);  // the nearest drawn ancestor
        for (int j : skeleton.topologicalOrder()) {
            const int p = skeleton.joint(j).parent;
            if (p < 0) continue;
            const int a = drawnJoint_[std::size_t(p)] ? p : anchor_[std::size_t(p)];
            anchor_[std::size_t(j)] = a;
            const float gap = (world[j].translation() - world[a].translation()).norm();
            const bool hidden = gap > 1e-7f && gap < 0.5f * sizes.jointRadius;
            drawnJoint_[std::size_t(j)] = !(hidden && skeleton.children(j).size() == 1 && !options.isSelected(index, j) &&
                                             j != heatJoint);
        }
        const auto color = [&](int j, const Vec3& plain) {
            if (options.isSelected(index, j) || j == heatJoint) return kSelectedColor;
            // A bone turns with its parent joint j, as do the vertices j weighs: in the hue
            // modes it wears j's hue, so the mesh's legend reads on it too.
            return hueJoints ? jointColor(j, n) : plain;
        };
        for (int j = 0; j < n; ++j) {
            if (!drawnJoint_[std::size_t(j)]) continue;
            const Mat4 joint = placedView * world[j].matrix();
            drawSolid(sphere, joint * Affine(Eigen::Scaling(sizes.jointRadius)).matrix(), color(j, kJointColor));
            const int a = anchor_[std::size_t(j)];
            if (a < 0) continue;
            // The bone from the drawn ancestor: j's own when that is its parent, else one box
            // over the joints left out between them.
            const int p = skeleton.joint(j).parent;
            const Vec3 offset = a == p ? pose[j].translation : Vec3(world[a].inverse() * world[j].translation());
            if (offset.norm() <= 1e-7f) continue;  // a zero-length bone has no direction
            drawSolid(cube, placedView * world[a].matrix() * boneBoxTransform(offset, sizes.boneHalfWidth).matrix(),
                      color(a, kBoneColor));
        }
    }

    void drawAxes(float length, float thickness, const Mat4& view, const Mat4& projection, const ViewOptions& options) {
        solid.use();
        solid.set("uProjection", projection);
        solid.set("uLightDirection", lightInView(view, options));
        solid.set("uFlat", 0);
        const Vec3 colors[3] = {{0.90f, 0.20f, 0.20f}, {0.25f, 0.80f, 0.25f}, {0.25f, 0.45f, 0.95f}};
        for (int axis = 0; axis < 3; ++axis) {
            Vec3 scale = Vec3::Constant(thickness);
            scale[axis] = length;
            Vec3 center = Vec3::Zero();
            center[axis] = 0.5f * length;
            const Affine bar = Eigen::Translation3f(center) * Eigen::Scaling(scale);
            drawSolid(cube, view * bar.matrix(), colors[axis]);
        }
        drawSolid(sphere, view * Affine(Eigen::Scaling(1.5f * thickness)).matrix(), Vec3(0.9f, 0.9f, 0.9f));
    }
};

Renderer::Renderer() {
    if (epoxy_gl_version() < 33)
        throw std::runtime_error("renderer: needs OpenGL 3.3 or later, the context has " +
                                 std::to_string(epoxy_gl_version() / 10) + "." + std::to_string(epoxy_gl_version() % 10));
    impl_ = std::make_unique<Impl>();
}

Renderer::~Renderer() = default;

void Renderer::finish() { glFinish(); }

std::string Renderer::glDescription() const {
    auto text = [](GLenum name) {
        const auto* s = reinterpret_cast<const char*>(glGetString(name));
        return std::string(s ? s : "?");
    };
    return "OpenGL " + text(GL_VERSION) + ", " + text(GL_RENDERER);
}

void Renderer::draw(const Scene& scene, const OrbitCamera& camera, const ViewOptions& options, const Viewport& viewport) {
    Impl& d = *impl_;
    glViewport(viewport.x, viewport.y, viewport.width, viewport.height);
    glScissor(viewport.x, viewport.y, viewport.width, viewport.height);
    glEnable(GL_SCISSOR_TEST);
    glClear(GL_DEPTH_BUFFER_BIT);
    d.drawBackground(options);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDisable(GL_CULL_FACE);
    glDisable(GL_BLEND);

    const Mat4 view = camera.view();
    const Mat4 projection = camera.projection(viewport.aspect());
    const Mat4 viewProjection = projection * view;

    const Bounds bounds = sceneRestBounds(scene);
    const float size = std::max(bounds.radius(), 1e-3f);
    const Instance* first = nullptr;
    for (const Instance& i : scene.instances)
        if (i.visible && !first) first = &i;
    // One pass of the scene, for the floor's shadow map and mirror image.
    const ScenePass pass = [&](const Mat4& passView, const Mat4& passProjection, bool depthOnly) {
        for (int i = 0; i < scene.size(); ++i) {
            const Instance& instance = scene.instances[i];
            if (!instance.visible) continue;
            if (options.showMesh) d.drawMesh(instance, i, passView, passProjection * passView, options, depthOnly ? d.depth : d.mesh);
            if (options.showSkeleton && (!depthOnly || !options.showMesh))
                d.drawSkeleton(instance, i, passView, passProjection, options);
        }
    };
    if (options.showFloor && first)
        d.floor.draw(scene, bounds, camera.eye(), view, projection, viewport, options, d.lines, pass);
    if (options.showAxes) {
        const float thickness = first ? 0.5f * skeletonSizes(first->character().skeleton).boneHalfWidth : 0.01f;
        d.drawAxes(0.6f * size, thickness, view, projection, options);
    }
    if (options.showMesh)
        for (int i = 0; i < scene.size(); ++i)
            if (scene.instances[i].visible) d.drawMesh(scene.instances[i], i, view, viewProjection, options, d.mesh);
    // A character without a mesh (a BVH's, a .skel alone) shows as its skeleton, a stick figure.
    bool bare = false;
    for (const Instance& i : scene.instances) bare = bare || (i.visible && !i.character().hasMesh());
    if (options.showSkeleton || bare) {
        // Over a mesh the skeleton would be hidden inside it: draw it on top (an x-ray).
        if (options.showMesh && options.showSkeleton) glClear(GL_DEPTH_BUFFER_BIT);
        for (int i = 0; i < scene.size(); ++i) {
            const Instance& instance = scene.instances[i];
            if (instance.visible && (options.showSkeleton || !instance.character().hasMesh()))
                d.drawSkeleton(instance, i, view, projection, options);
        }
    }
    glBindVertexArray(0);
    glUseProgram(0);
    glDisable(GL_SCISSOR_TEST);
}

std::vector<Vec3> Renderer::gpuSkinnedPositions(const Instance& instance, const SkinningMethod& method) {
    Impl& d = *impl_;
    CharacterBuffers& buffers = d.buffersFor(instance);
    if (!buffers.gpuSkinnable())
        throw std::runtime_error("renderer: " + instance.character().name + " has more weights than this driver's "
                                 "texture buffers hold; it is skinned on the CPU");
    if (!findGpuSkinningVariant(method.gpuVariant))
        throw std::runtime_error(std::string("renderer: ") + method.id + " has no GPU variant");
    const int skinning = d.prepareMesh(instance, buffers, method, SkinningDevice::Gpu, false);
    const int n = buffers.vertexCount();
    std::vector<Vec3> out(n, Vec3::Zero());
    if (n == 0) return out;

    // Drawing needs a complete framebuffer even with rasterization off, and a surfaceless
    // context has no default one: bind a 1x1 framebuffer of our own meanwhile.
    GLint previousFramebuffer = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &previousFramebuffer);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, d.feedbackFramebuffer());

    unsigned captured = 0;
    glGenBuffers(1, &captured);
    glBindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, captured);
    glBufferData(GL_TRANSFORM_FEEDBACK_BUFFER, GLsizeiptr(std::size_t(n) * sizeof(Vec3)), nullptr, GL_STATIC_READ);
    glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, captured);
    d.feedback.use();
    d.feedback.set("uViewProjection", Mat4(Mat4::Identity()));
    d.feedback.set("uSkinning", skinning);
    buffers.bindTextures();
    glEnable(GL_RASTERIZER_DISCARD);
    glBeginTransformFeedback(GL_POINTS);
    buffers.drawPoints();
    glEndTransformFeedback();
    glDisable(GL_RASTERIZER_DISCARD);
    glGetBufferSubData(GL_TRANSFORM_FEEDBACK_BUFFER, 0, GLsizeiptr(std::size_t(n) * sizeof(Vec3)), out.data());
    glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, 0);
    glDeleteBuffers(1, &captured);
    glUseProgram(0);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, GLuint(previousFramebuffer));
    return out;
}

}  // namespace marionette::render
