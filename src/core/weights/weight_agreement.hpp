// How close two sets of weights for the same mesh are: the fraction of vertices whose
// dominant joint agrees, and the mean over vertices of half the L1 distance between rows
// (0: identical, 1: disjoint), so automatic weights can be compared with hand-made ones.
//
// A row's top weight may be shared by several joints (0.5 and 0.5 at a seam between two
// bones). Such a tie agrees with the other row when the two rows' tied top joints have one in
// common, so the measure does not depend on how the joints are numbered.
#pragma once

#include "core/rig/skin_weights.hpp"

namespace marionette {

struct WeightAgreement {
    float dominantJointAgreement = 0.0f;  // in [0, 1]
    float meanRowDistance = 0.0f;         // in [0, 1] for normalized rows
};

// Both must have the same vertex count.
WeightAgreement compareWeights(const SkinWeights& a, const SkinWeights& b);

// The joint with the largest weight at v (the smallest index among equals); -1 for an empty row.
int dominantJoint(const SkinWeights& w, int v);

// Weights within this fraction of a row's largest one tie with it (a few float roundings of
// the same value, as normalizing equal weights gives).
constexpr float kTopWeightTie = 1e-6f;

// Do rows a[v] and b[v] share a top joint (ties included)? False when either row is empty.
bool dominantJointsAgree(const SkinWeights& a, const SkinWeights& b, int v);

}  // namespace marionette
