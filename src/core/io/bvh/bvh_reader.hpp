// BVH (Biovision hierarchy) motion files: a skeleton and one clip.
//
//     HIERARCHY
//     ROOT Hips
//     {
//       OFFSET 0 0 0
//       CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
//       JOINT Chest { OFFSET 0 5 0  CHANNELS 3 Zrotation Xrotation Yrotation  End Site { OFFSET 0 4 0 } }
//     }
//     MOTION
//     Frames: 2
//     Frame Time: 0.0333333
//     0 35 0  0 0 0  0 0 0
//     0 35 1  10 0 0  0 45 0
//
// Each joint has its own channel order: its rotation is the product of its rotation channels
// in the order listed (degrees; "Zrotation Xrotation Yrotation" is Rz * Rx * Ry), and any joint
// may have position channels, which replace that axis of its OFFSET (the root's are its place
// in the world). Local = Translate(translation) * R. The rest pose is the OFFSETs with no
// rotation, except that a joint with position channels rests where frame 0 puts it (a mocap
// root's OFFSET is 0 and its height is in the channels). An `End Site` becomes a joint of its own, named after its parent plus "_end", so
// the stick figure reaches the fingertips and the head's top. Joints are numbered in file
// order. Frame k is at time k * Frame Time; between frames the clip interpolates linearly.
// Lines end in LF or CRLF; tokens may share lines or not. Errors are `file:line: what`.
#pragma once

#include <string>
#include <string_view>

#include "core/anim/clip.hpp"
#include "core/rig/skeleton.hpp"

namespace marionette {

struct BvhMotion {
    Skeleton skeleton;
    Clip clip;  // named after the file; one track per joint with channels
    int frames = 0;
    float frameTime = 0;  // seconds
};

BvhMotion parseBvh(std::string_view text, const std::string& source);
BvhMotion readBvh(const std::string& path);

}  // namespace marionette
