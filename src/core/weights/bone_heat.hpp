// Automatic skinning weights by bone heat diffusion (Baran & Popovic 2007, "Automatic
// Rigging and Animation of 3D Characters").
//
// For each bone j, solve (D - L) w_j = D p_j on the mesh, where L is the cotangent
// Laplacian, D is diagonal with D_ii = c / d(i)^2 when the nearest bone to vertex i is j
// and visible from it (0 otherwise), and p_j indicates whether j is that nearest bone.
// One sparse factorization of (D - L) is shared by every bone.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "core/mesh.hpp"
#include "core/skeleton.hpp"
#include "core/skin_weights.hpp"

namespace marionette {

struct BoneHeatOptions {
    float heatConstant = 1.0f;      // c in D_ii = c / d^2 (the paper uses 1)
    float minWeight = 1e-3f;        // smaller weights are dropped, then rows renormalized
    int maxInfluences = 8;          // keep the largest ones
    // Called with a fraction in [0, 1] as the work progresses; may be empty.
    std::function<void(float)> progress;
};

struct BoneHeatResult {
    SkinWeights weights;                // normalized rows, one per vertex
    std::vector<std::string> notes;     // what was done about imperfect meshes, for the user
};

BoneHeatResult computeBoneHeatWeights(const Skeleton& skeleton, const Mesh& mesh, const BoneHeatOptions& options = {});

}  // namespace marionette
