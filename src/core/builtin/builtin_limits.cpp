// The built-ins' rest rotations are all identity, so their Euler axes are the world's at
// rest: x points to the character's left, y up, z forward. A human in the T pose raises an
// arm about z, swings it forward about -y (left arm) and twists it about x; bends the knee
// about +x and the elbow about y.
#include "core/builtin/builtin_limits.hpp"

#include "core/io/limits/limits_file.hpp"

namespace marionette {

namespace {

constexpr const char* kHumanoid = R"(# built-in humanoid: degrees, x left-right, y up, z forward at rest
spine       -30 60   -40 40   -35 35
chest       -20 30   -30 30   -25 25
neck        -40 50   -70 70   -40 40
head        -30 35   -35 35   -25 25
l_shoulder  -90 90  -120 45   -95 100
l_elbow     -90 90  -150 0     -5 5
l_wrist     -45 45   -30 30   -75 75
r_shoulder  -90 90   -45 120 -100 95
r_elbow     -90 90     0 150   -5 5
r_wrist     -45 45   -30 30   -75 75
l_hip      -120 30   -45 45   -30 50
l_knee        0 150   -5 5     -5 5
l_ankle     -30 50   -20 20   -25 25
r_hip      -120 30   -45 45   -50 30
r_knee        0 150   -5 5     -5 5
r_ankle     -30 50   -20 20   -25 25
)";

constexpr const char* kDog = R"(# built-in dog: degrees, x left-right, y up, z forward at rest
spine          -25 25   -25 25   -20 20
chest          -20 20   -20 20   -15 15
neck           -50 45   -60 60   -30 30
head           -40 40   -45 45   -30 30
tail           cone 80 twist -20 20
tail_mid       cone 60 twist -20 20
l_shoulder     -70 60   -15 15   -20 20
l_elbow       -130 10   -10 10   -10 10
l_wrist        -10 120  -10 10   -10 10
l_hip          -80 60   -15 15   -20 20
l_knee           0 120  -10 10   -10 10
l_hock        -120 10   -10 10   -10 10
l_ear          cone 45 twist -15 15
r_shoulder     -70 60   -15 15   -20 20
r_elbow       -130 10   -10 10   -10 10
r_wrist        -10 120  -10 10   -10 10
r_hip          -80 60   -15 15   -20 20
r_knee           0 120  -10 10   -10 10
r_hock        -120 10   -10 10   -10 10
r_ear          cone 45 twist -15 15
)";

constexpr const char* kLamp = R"(# built-in lamp: ball hinges, a full turn about the stand
shoulder  cone 80 twist -180 180
elbow     cone 150 twist -30 30
wrist     cone 120 twist -90 90
)";

}  // namespace

std::string builtinLimitsText(const std::string& builtinName) {
    if (builtinName == "humanoid") return kHumanoid;
    if (builtinName == "dog") return kDog;
    if (builtinName == "lamp") return kLamp;
    return {};
}

std::optional<JointLimits> builtinLimits(const Character& character) {
    if (character.sources.skeleton != "built-in " + character.name) return std::nullopt;
    const std::string text = builtinLimitsText(character.name);
    if (text.empty()) return std::nullopt;
    return parseLimits(text, "built-in " + character.name + ".limits", character.skeleton);
}

}  // namespace marionette
