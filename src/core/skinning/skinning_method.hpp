// Skinning methods as a table. Every method (linear blend, dual quaternions, and the ones
// research compares) is one entry: its id, its labels, its CPU deformer, the renderer's GPU
// variant if it has one, and any precomputation. The CLI's --method choices, the viewer's
// menus and split view, the renderer, scene files and `bench` all read this one list, so a
// new method is one new file (its entry) plus one line in skinning_methods.cpp.
//
// A method deforms from spans: the character's weights (through its cached PackedSkin and
// any per-method data, both on Character::derived), the joints' skinning transforms, and
// the rest positions, which a layer above (pose-space deformation) may replace with
// corrected ones without copying the character. Every method's result is affine in those
// per vertex (PSD's pull-back relies on it); a method that precomputes from the rest shape
// (CoR's centers, delta mush's smoothing and frames) keeps that data and moves each
// vertex's offset by its own per-vertex transform (CoR: the blended rotation; mush: the
// smoothed frames).
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/math.hpp"
#include "core/rig/character.hpp"
#include "core/skinning/fast_skinning.hpp"

namespace marionette {

struct SkinningInputs {
    const Character& character;
    std::span<const Affine> skinTransforms;  // M_j = T_j * B_j^-1, one per joint
    std::span<const Vec3> restPositions;     // empty: the character's own rest mesh
    // Or replacement rest positions already in the character's PackedSkin layout
    // (PackedSkin::packPositions): the kernel-backed methods read them as they are, with no
    // pass over the mesh to pack them (PoseSpaceDeformer::correctedRestPacked rewrites only
    // the blocks its examples move). When given, restPositions is ignored.
    std::span<const float> packedRestPositions = {};
};

struct SkinningOutputs {
    std::span<Vec3> positions;  // one per vertex
    std::span<Vec3> normals;    // one per vertex, or empty: positions only
};

struct SkinningMethod {
    const char* id;          // "lbs": what --method, scene files and JSON say
    const char* label;       // "Linear blend (LBS)": menus
    const char* shortLabel;  // "LBS": pane captions, legends
    const char* summary;     // one line for --help and the Help window
    // The renderer's vertex-shader variant (render/gpu_skinning.cpp), or nullptr when the
    // method runs on the CPU only (the renderer then uploads the CPU result).
    const char* gpuVariant;
    // Builds the method's per-character data ahead of time (cached on Character::derived),
    // so the first frame does not pay for it; nullptr when there is none. skin() builds it
    // on demand too.
    void (*prepare)(const Character& character);
    // Deforms the rest mesh. Output spans have the mesh's vertex count.
    void (*skin)(const SkinningInputs& in, const SkinningOutputs& out, const SkinOptions& options);
};

// Every method, in the order menus list them; the first is the default.
std::span<const SkinningMethod* const> skinningMethods();
const SkinningMethod& defaultSkinningMethod();
// nullptr when no method has that id.
const SkinningMethod* findSkinningMethod(std::string_view id);
// The ids, e.g. {"lbs", "dqs"}, for CLI11's IsMember and for messages.
std::vector<std::string> skinningMethodIds();

// Skins `character` with `method` into vectors sized here: the one call for code that just
// wants the posed mesh (the CLI, exporters, tests).
void skinCharacter(const SkinningMethod& method, const Character& character, std::span<const Affine> skinTransforms,
                   std::vector<Vec3>& positions, std::vector<Vec3>* normals = nullptr, const SkinOptions& options = {});

}  // namespace marionette
