// Sparse skinning weights: any number of influences per vertex, stored compactly as
// compressed rows (CSR). Vertex v's influences are entries [offsets[v], offsets[v+1]).
// Only nonzero weights are stored; within a row, joints are in increasing order.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace marionette {

// The influence policy that `weights` writes and `check` holds rigs to: at most this many
// joints per vertex. Four is what the interchange formats and engines hold per vertex (glTF's
// JOINTS_0, most game engines' default skin) and what a GPU skins with one vec4 of joints; bone
// heat's fifth and later weights are small (docs/weights.md), and the fast kernels pay for every
// influence row a block carries. `--max-influences` sets it for both commands.
constexpr int kDefaultMaxInfluences = 4;

struct SkinWeights {
    std::vector<std::uint32_t> offsets{0};  // vertexCount() + 1 entries
    std::vector<std::uint32_t> joints;
    std::vector<float> weights;

    int vertexCount() const { return static_cast<int>(offsets.size()) - 1; }
    int influenceCount(int v) const { return static_cast<int>(offsets[v + 1] - offsets[v]); }
    int maxInfluences() const;
    float rowSum(int v) const;
    // Appends one vertex's row; zero weights are dropped.
    void addRow(const std::vector<std::pair<std::uint32_t, float>>& row);
    // Weight of `joint` at vertex v (0 when it has none).
    float weight(int v, std::uint32_t joint) const;
};

// What normalization did, so a caller can tell the user.
struct NormalizeReport {
    int zeroRows = 0;                  // rows with no positive weight, bound to the fallback joint
    int firstZeroRow = -1;             // the first such vertex
    float minSum = 0.0f, maxSum = 0.0f;  // row sums before normalizing
};

// Scales every row to sum 1. A row with no positive sum cannot be scaled: it is bound
// rigidly to `fallbackJoint` (the root, usually) and counted in the report, never left silent.
NormalizeReport normalizeRows(SkinWeights& w, std::uint32_t fallbackJoint);

}  // namespace marionette
