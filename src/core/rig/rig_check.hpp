// A linter for rigs: what in a character's skeleton, mesh and raw weights will look wrong
// when it is posed. `marionette check` prints the findings; tests craft bad rigs for each.
//
// Serious (the character deforms wrongly, so `check` fails):
//   - weight rows that do not sum to 1 (beyond a tolerance): the literal SSD formula scales
//     such a vertex towards the origin;
//   - negative or non-finite weights;
//   - vertices with no weight: nothing moves them (the loader pins them to the root);
//   - duplicate vertices whose weights differ: the mesh tears open there when posed.
// Warnings (worth a look, often deliberate):
//   - more than K influences per vertex (GPU skinning and most engines take 4);
//   - joints that move no vertex (apart from the root, which the course files weight nowhere, and
//     leaves, which are usually end markers: those are notes);
//   - bones nearly parallel to z (within 0.81 degrees): the assignment draws a bone as a box
//     turned from z onto the bone with the frame z x d, which is unstable there and undefined
//     on z itself;
//   - degenerate triangles (repeated corners or no area): no normal, no shading.
// Notes: zero-length bones (the course files use them on purpose), duplicate vertices that
// share their weights (seams; harmless).
#pragma once

#include <string>
#include <vector>

#include "core/rig/character.hpp"

namespace marionette {

enum class Severity { Serious, Warning, Note };

struct RigFinding {
    Severity severity;
    std::string what;  // one line: `where: what is wrong (how many, the first one)`
};

struct RigCheckOptions {
    int maxInfluences = kDefaultMaxInfluences;  // the policy `weights` writes (skin_weights.hpp)
    float sumTolerance = 1e-3f;  // the course files' rows sum to 0.9996..1.0003
};

// `c.weights` must be the raw rows, as in the file (AssetSpec::rawWeights). Findings name
// the files in c.sources.
std::vector<RigFinding> checkRig(const Character& c, const RigCheckOptions& options = {});

int countSeverity(const std::vector<RigFinding>& findings, Severity s);

}  // namespace marionette
