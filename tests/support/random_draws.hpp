// Random vectors drawn in a fixed order. `Vec3(u(rng), u(rng), u(rng))` leaves the order of
// the three draws to the compiler (function arguments are unsequenced): GCC draws z first,
// Clang x, so `make test` (GCC) and `make test-asan` (Clang) would test different data, and a
// failure in one would not reproduce in the other. These draw x, then y, then z.
#pragma once

#include "core/math.hpp"

template <class V = marionette::Vec3, class Dist, class Rng>
V drawVec3(Dist& dist, Rng& rng) {
    const auto x = dist(rng);
    const auto y = dist(rng);
    const auto z = dist(rng);
    return V(x, y, z);
}
