// The renderer's GLSL 3.30 sources (internal).
#pragma once

namespace marionette::render::shaders {

// The skinned mesh's vertex shader (optionally skinning on the GPU), and the lit fragment
// shader it shares with the skeleton's solids (flat shading makes per-face normals there).
extern const char* const kMeshVertex;
extern const char* const kLitFragment;
// Spheres, boxes and axis bars: positions and normals through one model-view matrix.
extern const char* const kSolidVertex;
// Floor grid lines: colored lines that fade with distance from the grid's center.
extern const char* const kLineVertex;
extern const char* const kLineFragment;
// The background: one full-viewport triangle with a vertical gradient.
extern const char* const kBackgroundVertex;
extern const char* const kBackgroundFragment;

}  // namespace marionette::render::shaders
