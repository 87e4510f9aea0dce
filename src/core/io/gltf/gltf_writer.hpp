// Writes an Asset as glTF 2.0: .glb (one binary file) or .gltf (JSON with the buffer
// embedded as a data: URI, so the file stands alone). Every file passes the Khronos glTF
// Validator with no errors and no warnings (tests/io/gltf_validator_test.sh checks).
//
// Each character becomes: one node per joint, in joint order, with its rest translation,
// rotation and scale and its name; a skin over all of them with the character's inverse
// binds; one mesh whose primitives are the mesh's parts, with POSITION, NORMAL (of the rest
// mesh), TEXCOORD_0, and JOINTS_n / WEIGHTS_n for as many influences as the widest vertex
// has (weights normalized to sum 1); its materials, base color textures as PNG. The
// skinned mesh node sits at the scene's root, without a transform, as the spec asks.
// Vertices keep their order, except where UV seams split them (uv_seams.hpp): the copies
// come after the mesh's own vertices.
//
// Clips become animations on the joints' nodes (gltf_animation_writer.hpp): every clip,
// exactly except rotation splines, which are resampled within 1e-4 rad.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/io/asset.hpp"

namespace marionette {

struct GltfWriteOptions {
    bool binary = true;
    int character = -1;  // -1: every character, each with its own nodes, skin and mesh
    std::vector<std::string>* notes = nullptr;  // where the writer says what it approximated (resampled rotations)
};

std::vector<std::uint8_t> encodeGltf(const Asset& asset, const GltfWriteOptions& options);
// encodeGltf, written atomically (writeFileAtomically).
void writeGltf(const Asset& asset, const std::string& path, const GltfWriteOptions& options);

}  // namespace marionette
