#include "render/renderer.hpp"

#include <cmath>
#include <epoxy/gl.h>
#include <map>
#include <stdexcept>

#include "core/matrix_stack.hpp"
#include "core/mesh.hpp"
#include "render/character_buffers.hpp"
#include "render/floor_grid.hpp"
#include "render/gl_program.hpp"
#include "render/primitives.hpp"
#include "render/scene_bounds.hpp"
#include "render/shaders.hpp"
#include "render/skeleton_geometry.hpp"
#include "render/weight_colors.hpp"

namespace marionette::render {

namespace {
const Vec3 kJointColor{0.55f, 0.75f, 0.95f};
const Vec3 kBoneColor{0.85f, 0.85f, 0.80f};
const Vec3 kSelectedColor{1.00f, 0.60f, 0.15f};

bool contains(const std::vector<int>& list, int value) {
    for (int v : list)
        if (v == value) return true;
    return false;
}

// The normal matrix of a model-view: the inverse transpose of its linear part.
Mat3 normalMatrix(const Mat4& modelView) { return modelView.topLeftCorner<3, 3>().inverse().transpose(); }
}  // namespace

struct Renderer::Impl {
    GlProgram mesh{"mesh", {shaders::kMeshVertex, nullptr, shaders::kLitFragment, {}}};
    GlProgram feedback{"skinning feedback", {shaders::kMeshVertex, nullptr, nullptr, {"vWorldPosition"}}};
    GlProgram solid{"solid", {shaders::kSolidVertex, nullptr, shaders::kLitFragment, {}}};
    GlProgram lines{"lines", {shaders::kLineVertex, nullptr, shaders::kLineFragment, {}}};
    GlProgram background{"background", {shaders::kBackgroundVertex, nullptr, shaders::kBackgroundFragment, {}}};
    GpuPrimitive cube{unitCube()};
    GpuPrimitive sphere{unitSphere()};
    FloorGrid floor;
    unsigned emptyVao = 0;

    // GPU buffers per character, kept while the character lives; the weak pointer tells a
    // character that died from a new one that happens to get the same address.
    struct Entry {
        std::weak_ptr<const Character> owner;
        std::unique_ptr<CharacterBuffers> buffers;
    };
    std::map<const Character*, Entry> cache;
    AffineList jointScratch, skinScratch;
    std::vector<Vec3> normalScratch;

    Impl() {
        glGenVertexArrays(1, &emptyVao);
        for (GlProgram* p : {&mesh, &feedback}) {
            p->use();
            p->set("uInfluenceJoints", int(kUnitJoints));
            p->set("uInfluenceWeights", int(kUnitWeights));
            p->set("uJointMatrices", int(kUnitMatrices));
            p->set("uJointDualQuats", int(kUnitDualQuats));
        }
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

    CharacterBuffers& buffersFor(PosedCharacter& posed) {
        for (auto it = cache.begin(); it != cache.end();)
            it = it->second.owner.expired() ? cache.erase(it) : std::next(it);
        const CharacterPtr& owner = posed.characterPtr();
        Entry& entry = cache[owner.get()];
        if (!entry.buffers) {
            entry.owner = owner;
            entry.buffers = std::make_unique<CharacterBuffers>(*owner);
        }
        return *entry.buffers;
    }

    // Feeds the mesh to `program`: skinned on the CPU (positions uploaded) or on the GPU
    // (joint transforms uploaded). Returns the uSkinning value the vertex shader needs.
    int prepareMesh(PosedCharacter& posed, CharacterBuffers& buffers, const ViewOptions& options, bool wantNormals) {
        const Character& c = posed.character();
        if (options.skinningDevice == SkinningDevice::Gpu && buffers.gpuSkinnable()) {
            // Only forward kinematics runs on the CPU: no vertex is touched here.
            forwardKinematics(c.skeleton, posed.pose(), jointScratch);
            skinningTransforms(jointScratch, c.skeleton.inverseBinds(), skinScratch);
            buffers.useBindPositions(skinScratch, options.skinningMethod);
            return options.skinningMethod == SkinningMethod::LinearBlend ? 1 : 2;
        }
        const std::vector<Vec3>& positions = posed.positions();
        if (wantNormals) vertexNormals(positions, c.mesh.triangles, normalScratch);
        buffers.useSkinnedPositions(positions, wantNormals ? &normalScratch : nullptr);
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

    void drawMesh(PosedCharacter& posed, const Mat4& view, const Mat4& viewProjection, const ViewOptions& options) {
        const Character& c = posed.character();
        if (c.mesh.triangleCount() == 0) return;
        CharacterBuffers& buffers = buffersFor(posed);
        const int skinning = prepareMesh(posed, buffers, options, options.shading == Shading::Smooth);
        buffers.useColors(c, options.colorMode, options.effectiveHeatJoint(), options.meshColor);
        mesh.use();
        mesh.set("uViewProjection", viewProjection);
        mesh.set("uView", view);
        mesh.set("uSkinning", skinning);
        mesh.set("uFlat", options.shading == Shading::Flat ? 1 : 0);
        mesh.set("uLightDirection", Vec3(options.lightDirection.normalized()));
        buffers.bindTextures();
        buffers.drawTriangles();
    }

    void drawSolid(const GpuPrimitive& shape, const Mat4& modelView, const Vec3& color) {
        solid.set("uModelView", modelView);
        solid.set("uNormalMatrix", normalMatrix(modelView));
        solid.set("uColor", color);
        shape.draw();
    }

    // The assignment's skeleton view: walk the hierarchy with the matrix stack, camera
    // first; at each joint a sphere, and a box along each bone to a child, pushed and
    // popped before the children are entered.
    void drawSkeleton(PosedCharacter& posed, const Mat4& view, const Mat4& projection, const ViewOptions& options) {
        const Character& c = posed.character();
        const Skeleton& skeleton = c.skeleton;
        if (skeleton.empty()) return;
        SkeletonSizes sizes = skeletonSizes(skeleton);
        if (options.jointRadius > 0) sizes.jointRadius = options.jointRadius;
        if (options.boneHalfWidth > 0) sizes.boneHalfWidth = options.boneHalfWidth;
        const bool hueJoints = options.colorMode == ColorMode::JointHues || options.colorMode == ColorMode::DominantJoint;
        const int heatJoint = options.colorMode == ColorMode::WeightHeat ? options.effectiveHeatJoint() : -1;

        solid.use();
        solid.set("uProjection", projection);
        solid.set("uLightDirection", Vec3(options.lightDirection.normalized()));
        solid.set("uFlat", 0);
        MatrixStack stack;
        stack.reserve(64);
        stack.push(view);
        const Pose& pose = posed.pose();
        skeleton.walk(
            [&](int j) {
                stack.push(poseLocal(skeleton, pose, j));
                const bool selected = contains(options.selectedJoints, j) || j == heatJoint;
                Vec3 jointColorHere = hueJoints ? jointColor(j, skeleton.size()) : kJointColor;
                if (selected) jointColorHere = kSelectedColor;
                stack.push(Affine(Eigen::Scaling(sizes.jointRadius)));
                drawSolid(sphere, stack.top(), jointColorHere);
                stack.pop();
                for (int child : skeleton.children(j)) {
                    const Vec3 offset = skeleton.restLocal(child).translation();
                    if (offset.norm() <= 1e-7f) continue;  // a zero-length bone has no direction
                    stack.push(boneBoxTransform(offset, sizes.boneHalfWidth));
                    // A bone turns with its parent joint j, as do the vertices j weighs: in
                    // the hue modes it wears j's hue, so the mesh's legend reads on it too.
                    const Vec3 boneColor = hueJoints ? jointColor(j, skeleton.size()) : kBoneColor;
                    drawSolid(cube, stack.top(), selected ? kSelectedColor : boneColor);
                    stack.pop();
                }
            },
            [&](int) { stack.pop(); });
    }

    // The world axes from the origin: X red, Y green, Z blue, as thin bars (core-profile
    // lines are one pixel wide) with a sphere at the origin.
    void drawAxes(float length, float thickness, const Mat4& view, const Mat4& projection, const ViewOptions& options) {
        solid.use();
        solid.set("uProjection", projection);
        solid.set("uLightDirection", Vec3(options.lightDirection.normalized()));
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

std::string Renderer::glDescription() const {
    auto text = [](GLenum name) {
        const auto* s = reinterpret_cast<const char*>(glGetString(name));
        return std::string(s ? s : "?");
    };
    return "OpenGL " + text(GL_VERSION) + ", " + text(GL_RENDERER);
}

void Renderer::draw(const std::vector<PosedCharacter*>& characters, const OrbitCamera& camera,
                    const ViewOptions& options, const Viewport& viewport) {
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
    for (PosedCharacter* c : characters) c->setSkinningMethod(options.skinningMethod);

    const Bounds scene = sceneBounds(characters);
    const float size = std::max(scene.radius(), 1e-3f);
    if (options.showFloor && !characters.empty()) d.floor.draw(d.lines, scene, viewProjection);
    if (options.showAxes) {
        const float thickness = characters.empty() ? 0.01f : 0.5f * skeletonSizes(characters.front()->character().skeleton).boneHalfWidth;
        d.drawAxes(0.6f * size, thickness, view, projection, options);
    }
    if (options.showMesh)
        for (PosedCharacter* c : characters) d.drawMesh(*c, view, viewProjection, options);
    if (options.showSkeleton) {
        // Over a mesh the skeleton would be hidden inside it: draw it on top (an x-ray).
        if (options.showMesh) glClear(GL_DEPTH_BUFFER_BIT);
        for (PosedCharacter* c : characters) d.drawSkeleton(*c, view, projection, options);
    }
    glBindVertexArray(0);
    glUseProgram(0);
    glDisable(GL_SCISSOR_TEST);
}

std::vector<Vec3> Renderer::gpuSkinnedPositions(PosedCharacter& posed, SkinningMethod method) {
    Impl& d = *impl_;
    CharacterBuffers& buffers = d.buffersFor(posed);
    if (!buffers.gpuSkinnable())
        throw std::runtime_error("renderer: " + posed.character().name + " has more weights than this driver's "
                                 "texture buffers hold; it is skinned on the CPU");
    ViewOptions options;
    options.skinningDevice = SkinningDevice::Gpu;
    options.skinningMethod = method;
    const int skinning = d.prepareMesh(posed, buffers, options, false);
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
