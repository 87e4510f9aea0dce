// One character's mesh in GL buffers (internal to the renderer): triangles, bind and posed
// positions and normals, per-vertex colors, and the weights as texture buffers for GPU
// skinning (compressed rows, any number of influences a vertex).
#pragma once

#include <vector>

#include "core/character.hpp"
#include "core/skinning/skinning.hpp"
#include "render/view_options.hpp"

namespace marionette::render {

// Texture units the mesh shader's samplers are bound to.
enum TextureUnit : int { kUnitJoints = 0, kUnitWeights = 1, kUnitMatrices = 2, kUnitDualQuats = 3 };

class CharacterBuffers {
public:
    explicit CharacterBuffers(const Character& character);
    ~CharacterBuffers();
    CharacterBuffers(const CharacterBuffers&) = delete;
    CharacterBuffers& operator=(const CharacterBuffers&) = delete;

    // CPU skinning: the skinned positions (and smooth normals, or none for flat shading).
    void useSkinnedPositions(const std::vector<Vec3>& positions, const std::vector<Vec3>* normals);
    // GPU skinning: the bind mesh goes in, the joints' M_j = T_j * B_j^-1 go to the shader
    // as matrices (linear blend) or dual quaternions.
    void useBindPositions(const AffineList& skinTransforms, SkinningMethod method);
    // Recomputes the vertex colors when the mode (or its joint, or the plain color) changed.
    void useColors(const Character& character, ColorMode mode, int heatJoint, const Vec3& plain);

    void bindTextures() const;
    void drawTriangles() const;
    void drawPoints() const;  // every vertex once, for transform feedback
    int vertexCount() const { return vertexCount_; }
    // False when the weights or joints exceed the driver's texture buffer size: the renderer
    // skins on the CPU then.
    bool gpuSkinnable() const { return gpuSkinnable_; }

private:
    void pointAttribute(unsigned buffer, int location);

    int vertexCount_ = 0, indexCount_ = 0;
    unsigned vao_ = 0;
    unsigned indexBuffer_ = 0, bindPositions_ = 0, bindNormals_ = 0, posedPositions_ = 0, posedNormals_ = 0;
    unsigned colors_ = 0, influences_ = 0;
    unsigned jointsBuffer_ = 0, weightsBuffer_ = 0, matricesBuffer_ = 0, dualQuatsBuffer_ = 0;
    unsigned jointsTexture_ = 0, weightsTexture_ = 0, matricesTexture_ = 0, dualQuatsTexture_ = 0;
    bool gpuSkinnable_ = true;
    bool haveColors_ = false;
    ColorMode colorMode_ = ColorMode::Plain;
    int colorJoint_ = -1;
    Vec3 plainColor_ = Vec3::Zero();
};

}  // namespace marionette::render
