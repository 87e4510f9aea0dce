// One character's mesh in GL buffers (internal to the renderer): triangles, rest and posed
// positions and normals, per-vertex colors, texture coordinates, and the weights as texture
// buffers for GPU skinning (compressed rows, any number of influences a vertex). Instances
// of one character share these; each draw uploads what is its own (skinned positions or
// joint data).
//
// Where the mesh's UVs are per corner (UV seams, core/rig/uv_seams.hpp) the GPU's vertices
// are the split ones: the mesh's own first, in order, then the copies, whose positions,
// normals and colors are gathered from the vertices they copy.
#pragma once

#include <vector>

#include <cstdint>
#include <span>

#include "core/rig/character.hpp"
#include "render/color_modes.hpp"
#include "render/gpu_skinning.hpp"

namespace marionette::render {

// Texture units the mesh shader's samplers are bound to.
enum TextureUnit : int { kUnitJoints = 0, kUnitWeights = 1, kUnitJointData = 2, kUnitBaseColor = 3 };

// A run of indices drawn with one material (-1: none, the view's plain color).
struct DrawRange {
    int firstIndex = 0, indexCount = 0;
    int material = -1;
}; 

class CharacterBuffers {
public:
    explicit CharacterBuffers(const Character& character);
    ~CharacterBuffers();
    CharacterBuffers(const CharacterBuffers&) = delete;
    CharacterBuffers& operator=(const CharacterBuffers&) = delete;

    // CPU skinning: the skinned positions (and smooth normals, or none for flat shading).
    void useSkinnedPositions(const std::vector<Vec3>& positions, const std::vector<Vec3>* normals);
    // GPU skinning: the rest mesh goes in, the joints' M_j = T_j * B_j^-1 go to the shader
    // in the variant's layout (and, for a variant that needs them, the character's centers
    // of rotation, uploaded on first use).
    void useRestPositions(const Character& character, std::span<const Affine> skinTransforms,
                          const GpuSkinningVariant& variant);
    // Recomputes the vertex colors when the mode (or its joint, or the plain color, or for
    // a mode that depends on the pose, the pose) changed. poseKey identifies the pose and
    // poseSource which skinned mesh it is (an instance's under one method: split panes
    // of one pose differ, and instances of one character share these buffers).
    void useColors(const ColorModeInfo& mode, const ColorInput& input, std::uint64_t poseKey,
                   const void* poseSource = nullptr);

    void bindTextures() const;
    void drawTriangles() const;
    // The mesh's parts (one range for a mesh without parts), and one range of them.
    const std::vector<DrawRange>& ranges() const { return ranges_; }
    void drawRange(const DrawRange& range) const;
    void drawPoints() const;  // every vertex once, for transform feedback
    int vertexCount() const { return vertexCount_; }
    // False when the weights or joints exceed the driver's texture buffer size: the renderer
    // skins on the CPU then.
    bool gpuSkinnable() const { return gpuSkinnable_; }

private:
    void pointAttribute(unsigned buffer, int location);
    // Per mesh vertex in, per GPU vertex out (the copies at UV seams gathered).
    const std::vector<Vec3>& gathered(const std::vector<Vec3>& perVertex) const;

    int vertexCount_ = 0, indexCount_ = 0;
    std::vector<std::uint32_t> copyOf_;  // per GPU vertex past the mesh's own: the mesh vertex it copies
    std::vector<DrawRange> ranges_;
    mutable std::vector<Vec3> gatherScratch_;
    unsigned vao_ = 0;
    unsigned indexBuffer_ = 0, bindPositions_ = 0, bindNormals_ = 0, posedPositions_ = 0, posedNormals_ = 0;
    unsigned colors_ = 0, influences_ = 0, uvs_ = 0, centers_ = 0;
    unsigned jointsBuffer_ = 0, weightsBuffer_ = 0, jointDataBuffer_ = 0;
    unsigned jointsTexture_ = 0, weightsTexture_ = 0, jointDataTexture_ = 0;
    bool gpuSkinnable_ = true;
    bool haveColors_ = false;
    const ColorModeInfo* colorMode_ = nullptr;
    int colorJoint_ = -1;
    Vec3 plainColor_ = Vec3::Zero();
    std::uint64_t colorPose_ = 0;
    const void* colorPoseSource_ = nullptr;
    std::vector<float> texels_;
    std::vector<Vec3> colorScratch_;
};

}  // namespace marionette::render
