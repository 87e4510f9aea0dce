// The deformer shared by the kernel-backed methods (LBS, DQS, CoR): the character's cached
// PackedSkin through skinPacked, with replacement rest positions packed on the fly (or
// taken as they are when they come packed).
#pragma once

#include "core/skinning/skinning_method.hpp"

namespace marionette {

// centers, corSharedJointPairs: CoR's per-vertex centers in the packed layout and its
// weights' joint pairs that share a vertex (skinPacked).
void skinWithBlend(BlendKind blend, const SkinningInputs& in, const SkinningOutputs& out, const SkinOptions& options,
                   std::span<const float> centers = {}, std::span<const std::int32_t> corSharedJointPairs = {});

}  // namespace marionette
