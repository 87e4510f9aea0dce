// The mesh vertex shader's skinning variants (internal to the renderer), one per
// SkinningMethod::gpuVariant. Each says which branch of the shader skins
// (shaders::kMeshVertex's uSkinning) and how M_j = T_j * B_j^-1 becomes the RGBA32F texels
// the shader reads for joint j. A method with a GPU shader: its GLSL function in
// shaders.cpp and one line here.
#pragma once

#include <span>
#include <vector>

#include "core/math.hpp"

namespace marionette::render {

struct GpuSkinningVariant {
    const char* id;      // matches SkinningMethod::gpuVariant
    int shaderMode;      // uSkinning (0 means the positions are already skinned)
    int texelsPerJoint;  // RGBA32F texels per joint in the joint data buffer
    // Appends texelsPerJoint * 4 floats per joint to `out` (cleared first).
    void (*jointTexels)(std::span<const Affine> skinTransforms, std::vector<float>& out);
    // The shader also reads a per-vertex center (aCenter: CoR's centers of rotation).
    bool vertexCenters = false;
};

std::span<const GpuSkinningVariant> gpuSkinningVariants();
// nullptr for a null id (a CPU-only method) or an unknown one.
const GpuSkinningVariant* findGpuSkinningVariant(const char* id);
// The most texels any variant needs per joint: what the joint data buffer is sized for.
int maxTexelsPerJoint();

}  // namespace marionette::render
