// What the renderer shows and how: everything a viewer toggles, in one plain value.
#pragma once

#include <vector>

#include "core/math.hpp"
#include "core/skinning/skinning.hpp"

namespace marionette::render {

// How the mesh is colored (see weight_colors.hpp for the colors and legend.hpp for what they mean).
enum class ColorMode {
    Plain,           // one material color
    JointHues,       // each joint its own hue, each vertex the weighted blend of its joints' hues
    WeightHeat,      // one joint's weights as a heat map (ViewOptions::heatJoint)
    DominantJoint,   // each vertex the hue of the joint with its largest weight
    InfluenceCount,  // how many joints move each vertex
};
const char* colorModeName(ColorMode m);  // "plain", "joints", "heat", "dominant", "influences"
// Accepts the names colorModeName gives; false for anything else.
bool parseColorMode(const char* name, ColorMode& out);

enum class Shading { Flat, Smooth };

// Where the skinning runs: the CPU kernels of src/core (the reference, the default) or
// the renderer's vertex shader (only the joint transforms leave the CPU each frame).
enum class SkinningDevice { Cpu, Gpu };

struct ViewOptions {
    bool showMesh = true;
    bool showSkeleton = false;
    bool showAxes = false;
    bool showFloor = true;
    Shading shading = Shading::Flat;

    ColorMode colorMode = ColorMode::Plain;
    int heatJoint = -1;  // WeightHeat's joint; -1: the first selected joint (or joint 0)

    // Selected joints are drawn highlighted in the skeleton view.
    std::vector<int> selectedJoints;

    SkinningDevice skinningDevice = SkinningDevice::Cpu;
    // Applied to each drawn PosedCharacter (setSkinningMethod) before it is drawn.
    SkinningMethod skinningMethod = SkinningMethod::LinearBlend;

    // Skeleton sizes: <= 0 picks them from the character (0.025 on the course models,
    // proportional to the skeleton's size otherwise).
    float jointRadius = 0.0f;
    float boneHalfWidth = 0.0f;

    Vec3 backgroundTop{0.36f, 0.42f, 0.50f};     // a vertical gradient, top to bottom
    Vec3 backgroundBottom{0.13f, 0.14f, 0.17f};
    Vec3 meshColor{0.80f, 0.70f, 0.60f};
    Vec3 lightDirection{-0.4f, 0.8f, 0.6f};      // towards the light, in camera space

    // The joint WeightHeat shows under these options.
    int effectiveHeatJoint() const;
};

}  // namespace marionette::render
