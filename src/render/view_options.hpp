// What the renderer shows and how: everything a viewer toggles, in one plain value.
#pragma once

#include <span>
#include <vector>

#include "core/math.hpp"
#include "core/scene/scene.hpp"
#include "core/skinning/skinning_method.hpp"

namespace marionette::render {

// How the mesh is colored. The table of modes (color_modes.hpp) gives each one's name,
// label, colors and legend; menus and --colors read it.
enum class ColorMode {
    Plain,           // the material's color
    JointHues,       // each joint its own hue, each vertex the weighted blend of its joints' hues
    WeightHeat,      // one joint's weights as a heat map (ViewOptions::heatJoint)
    DominantJoint,   // each vertex the hue of the joint with its largest weight
    InfluenceCount,  // how many joints move each vertex
    Strain,          // each vertex's edge-length strain in the pose (a heat map)
};

enum class Shading { Flat, Smooth };

// Where the skinning runs: the CPU kernels of src/core (the reference, the default) or
// the renderer's vertex shader (only the joint transforms leave the CPU each frame).
// Methods without a GPU variant are skinned on the CPU either way.
enum class SkinningDevice { Cpu, Gpu };

struct ViewOptions {
    bool showMesh = true;
    bool showSkeleton = false;
    bool showAxes = false;
    bool showFloor = true;
    Shading shading = Shading::Flat;

    ColorMode colorMode = ColorMode::Plain;
    // In the plain color mode, the parts' materials (base color factor and texture) instead
    // of meshColor; false shows every mesh in meshColor (the viewer's `t`, render --no-textures).
    bool showTextures = true;
    // WeightHeat's joint; -1: the first selected joint of each instance (or joint 0).
    int heatJoint = -1;

    // Selected joints, drawn highlighted in the skeleton view.
    std::vector<JointRef> selectedJoints;

    SkinningDevice skinningDevice = SkinningDevice::Cpu;
    // Draw every instance with this method instead of its own (a split view's pane);
    // nullptr: each instance's own.
    const SkinningMethod* methodOverride = nullptr;

    // Skeleton sizes: <= 0 picks them from the character (0.025 on the course models,
    // proportional to the skeleton's size otherwise).
    float jointRadius = 0.0f;
    float boneHalfWidth = 0.0f;

    Vec3 backgroundTop{0.36f, 0.42f, 0.50f};     // a vertical gradient, top to bottom
    Vec3 backgroundBottom{0.13f, 0.14f, 0.17f};
    Vec3 meshColor{0.80f, 0.70f, 0.60f};
    Vec3 lightDirection{-0.4f, 0.8f, 0.6f};      // towards the light, in camera space

    // The method instance i is drawn with under these options.
    const SkinningMethod& methodFor(const Instance& instance) const {
        return methodOverride ? *methodOverride : *instance.method;
    }
    // The joint WeightHeat shows on instance `instance` under these options.
    int effectiveHeatJoint(int instance = 0) const;
    bool isSelected(int instance, int joint) const;
};

}  // namespace marionette::render
