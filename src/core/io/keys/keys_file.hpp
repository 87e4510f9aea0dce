// Keyframe files (.keys), text:
//
//     # wave
//     key 0                  <- key TIME [step|linear|spline]: seconds; the word sets the
//     0 0 0                     interpolation from this key to each keyed joint's next key
//     key 0.5 linear            (default spline)
//     0 0 0                  <- then up to one line per joint, in joint order, in pose-file
//     0 0 0.8                   v2 form (pose_file.hpp): rx ry rz [t X Y Z] [s X Y Z]
//     key 1.25
//     0 0 0
//     0 0 -0.4
//
// Each joint line is that joint's key at TIME; joints after the key's last line get no key
// then, and a joint keyed nowhere keeps its rest values. Key times strictly increase. `#`
// comments and blank lines anywhere. The clip is named after the file, and lasts until its
// last key. Errors are `file:line: what`.
//
// A joint line means what it means in a pose file: angles on top of the joint's rest
// rotation, and a line without `t` (or `s`) is the rest translation (or scale) at that key.
// Read for a skeleton, the clip holds exactly that, as absolute local channels like every
// other Clip. Read without one (`info x.keys`, a clips-only asset), the rest pose is taken as
// the identity and `t`/`s` are keys only where written: the same clip for a skeleton whose
// rest rotations are the identity and whose joints have `t` on all their keys or on none.
#pragma once

#include <string>
#include <string_view>

#include "core/anim/clip.hpp"
#include "core/rig/skeleton.hpp"

namespace marionette {

// `skeleton` may be null (see above). With one, more joint lines in a key than it has
// joints is an error.
Clip parseKeys(std::string_view text, const std::string& source, const Skeleton* skeleton);
Clip readKeys(const std::string& path, const Skeleton* skeleton);

// The clip as a .keys file for `skeleton`. Every key time of any channel becomes a `key`
// line with lines for joints 0 up to the last one keyed then; each line is the clip's value
// at that time (so every joint's keys keep their exact values). What the format cannot say
// is approximated: a cubic segment is written as spline, and one interpolation word serves
// every joint keyed at a time (the first keyed channel's).
std::string formatKeys(const Clip& clip, const Skeleton& skeleton);
// formatKeys, written atomically.
void writeKeys(const std::string& path, const Clip& clip, const Skeleton& skeleton);

}  // namespace marionette
