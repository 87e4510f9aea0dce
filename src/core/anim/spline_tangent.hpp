// The tangent of Marionette's spline keys on translation and scale (track_segment.hpp): dp/dt
// at key k, Catmull-Rom on non-uniform knots, (p[k+1] - p[k-1]) / (t[k+1] - t[k-1]), one-sided
// at the ends. Defined beside the segments that use it (track_segment.cpp), declared here for
// the glTF writer, which stores it as CUBICSPLINE tangents so that the file's Hermite is this
// spline.
#pragma once

#include "core/anim/clip.hpp"

namespace marionette {

Vec3 splineTangent(const Keyframes<Vec3>& keys, int k);

}  // namespace marionette
