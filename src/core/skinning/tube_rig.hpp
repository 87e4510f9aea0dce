// A closed tube along a straight chain of joints: the rig with a real surface that the
// deformers' tests and benchmarks share. Its shape is known (a capped cylinder, so its
// volume and each joint's region can be computed by hand), its size is a parameter (from
// a few hundred vertices to a million), and its weights blend `influences` joints along
// the chain, like an arm's upper arm, forearm and hand.
#pragma once

#include "core/rig/character.hpp"

namespace marionette {

struct TubeRigSpec {
    int joints = 3;           // a chain along +x: joint j at (j * boneLength, 0, 0) + jointOffset
    float boneLength = 1.0f;  // the last joint's bone ends the tube at x = joints * boneLength
    float radius = 0.25f;
    int rings = 48;           // vertex rings along the tube (at least 2)
    int sides = 24;           // vertices around each ring (at least 3)
    int influences = 2;       // joints per vertex: the nearest along the chain (1: rigid bones)
    // Width of each joint's weight falloff, as a fraction of a bone: weights fall off as a
    // Gaussian of the distance to the joint's bone middle, so two neighbors share a vertex
    // 50/50 right at their joint.
    float falloff = 0.35f;
    // Where the joints sit across the tube: (0, 0) on its axis; anatomical joints sit off
    // the limb's axis (an elbow towards the back of the arm), which makes a bend's rotation
    // about the joint swell or squeeze the limb.
    Eigen::Vector2f jointOffset{0.0f, 0.0f};  // (y, z)
};

// Vertices are ring by ring (sides per ring), then the two cap centers; triangles wind
// outwards. Inverse binds are the rest pose's.
CharacterPtr makeTubeRig(const TubeRigSpec& spec);

}  // namespace marionette
