// Delta mush (Mancewicz et al. 2014): a smooth, artist-friendly correction of any skinning.
//
// At rest, the mesh is smoothed (N iterations of uniform Laplacian smoothing) and each
// vertex's delta from its smoothed position is stored in a tangent frame of the smoothed
// mesh. At run time the LBS result is smoothed the same way, which removes LBS's collapses
// and kinks along with the detail, and the deltas are added back in the smoothed posed
// mesh's frames, which brings the detail back turned the way the surface turned.
//
// The surface is welded first (coincident vertices, as at UV seams, smooth as one), so a
// seam never opens. A frame: the normal of the smoothed surface (the area-weighted sum of
// its incident triangles' normals), a tangent towards the vertex's first neighbor
// projected off it, and their cross product. Vertices without neighbors keep their LBS
// position (their delta is zero).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "core/math.hpp"
#include "core/rig/character.hpp"
#include "core/skinning/fast_skinning.hpp"

namespace marionette {

struct DeltaMushOptions {
    int iterations = 10;  // smoothing passes: more smooths wider regions (and costs more)
    float step = 0.5f;    // each pass moves a vertex this far towards its neighbors' mean (0..1]
};

class DeltaMush {
public:
    DeltaMush(const Mesh& mesh, const DeltaMushOptions& options = {});

    int vertexCount() const { return static_cast<int>(welded_.size()); }
    int weldedCount() const { return static_cast<int>(offsets_.size()) - 1; }
    const DeltaMushOptions& options() const { return options_; }

    // From the skinned (LBS) positions of the rest mesh to the delta-mushed ones; normals
    // (the rest mesh's smooth normals, carried through the frames) when `normals` is not
    // empty. restOffsets: per-vertex corrections of the rest mesh (pose-space deformation),
    // carried in the frames like the deltas; empty for none. Spans have vertexCount()
    // entries; `positions` may be `skinned` itself.
    void apply(std::span<const Vec3> skinned, std::span<Vec3> positions, std::span<Vec3> normals,
               std::span<const Vec3> restOffsets, const SkinOptions& options) const;

private:
    friend class FoldedDeltaMush;  // the same surface and deltas, the smoothing folded into the weights
    struct Frame {
        Vec3 tangent, bitangent, normal;
    };
    // Smooths `p` (welded vertices, 4 floats each) in place; `scratch` is the other buffer.
    void smooth(std::vector<float>& p, std::vector<float>& scratch, const SkinOptions& options) const;
    Frame frameAt(const std::vector<float>& p, std::uint32_t w) const;

    DeltaMushOptions options_;
    std::vector<std::uint32_t> welded_;                    // vertex -> welded vertex
    std::vector<std::uint32_t> representative_;            // welded vertex -> one of its vertices
    std::vector<std::uint32_t> offsets_, neighbors_;       // welded adjacency (CSR), unique, sorted
    std::vector<std::uint32_t> fanOffsets_, fanTriangles_;  // welded vertex -> incident triangles
    std::vector<std::array<std::uint32_t, 3>> triangles_;  // in welded vertices
    std::vector<Vec3> deltas_;       // per vertex, in its welded vertex's smoothed rest frame
    std::vector<Vec3> frameNormals_; // per vertex: its rest normal in that frame
    std::vector<Frame> restFrames_;  // per welded vertex, for restOffsets
};

// The character's delta mush data at the default options, built on first use and cached
// on it (Character::derived).
std::shared_ptr<const DeltaMush> deltaMush(const Character& character);

}  // namespace marionette
