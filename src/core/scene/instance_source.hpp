// Where an instance's data came from, as a scene file names it, so that saving the scene
// writes the same references back. Paths are as the program opens them (relative to the
// working directory, or absolute); a scene file stores them relative to itself.
#pragma once

#include <cstdint>
#include <string>

namespace marionette {

struct InstanceSource {
    std::string model;               // the MODEL: a file, a course prefix or a built-in name
    std::string pose;                // the pose file the pose was read from, if any ...
    std::uint64_t poseRevision = 0;  // ... at this pose revision: once edited, it needs a new file
    std::string anim;                // the file the instance's clip came from, if any

    friend bool operator==(const InstanceSource&, const InstanceSource&) = default;
};

}  // namespace marionette
