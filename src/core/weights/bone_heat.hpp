// Automatic skinning weights by bone heat diffusion (Baran & Popovic 2007, "Automatic
// Rigging and Animation of 3D Characters").
//
// For each joint j, solve (-L + A H) w_j = A H p_j on the mesh, where L is the cotangent
// Laplacian, A the vertex areas (so A^-1 L is the discrete Laplace operator), H is diagonal
// with H_ii = c / d(i)^2, d(i) the distance from vertex i to its nearest bone that is
// visible from it (no triangle crosses the segment between them; 0 when none is), and p_j
// indicates whether that bone is owned by j (shared equally between bones at the same
// distance). One sparse factorization of (-L + A H) serves every joint, and the weights sum
// to 1 at every vertex because the p_j do.
//
// Bones are segments from a joint to each child, owned by the parent end (see
// bone_segments.hpp for the root, leaves and zero-length bones). Imperfect meshes are
// handled and reported in BoneHeatResult::notes: duplicate vertices are welded,
// degenerate triangles skipped, cotangents clamped, and any connected piece that no bone is
// visible from is heated from its nearest bones regardless of visibility.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "core/rig/mesh.hpp"
#include "core/rig/skeleton.hpp"
#include "core/rig/skin_weights.hpp"

namespace marionette {

struct BoneHeatOptions {
    float heatConstant = 1.0f;      // c in H_ii = c / d^2 (the paper uses 1)
    float minWeight = 1e-3f;        // smaller weights are dropped, then rows renormalized
    int maxInfluences = kDefaultMaxInfluences;  // keep the largest ones (skin_weights.hpp: the policy)
    // Length of a leaf joint's own bone, as a fraction of its incoming bone (0: leaves get no
    // weight). The course files give hands and feet to the leaf joints, so the default does too.
    float leafBoneFraction = 0.5f;
    // A joint that must get no weight, or -1. The .attach format has no column for file
    // joint 0 (whichever joint that is), so `weights` passes 0: that joint's bones give no
    // heat, the vertices around them are weighted by the bones near them instead, and every
    // row still sums to 1 over the joints the file can hold.
    int unweightedJoint = -1;
    // Called with a fraction in [0, 1] as the work progresses; may be empty.
    std::function<void(float)> progress;
};

struct BoneHeatResult {
    SkinWeights weights;                // normalized rows, one per vertex, joints in skeleton indices
    std::vector<std::string> notes;     // what was done about imperfect meshes, for the user
    // What leaving out options.unweightedJoint cost: how many bones it owned, and how many
    // vertices lie nearer to one of them than to any other bone (0 and 0 when it owned none).
    int unweightedBones = 0;
    int unweightedVertices = 0;
};

BoneHeatResult computeBoneHeatWeights(const Skeleton& skeleton, const Mesh& mesh, const BoneHeatOptions& options = {});

}  // namespace marionette
