// Loading a whole character: a prefix P (P.skel, P.obj, P.attach, as the assignment's
// `a2 data/Model1`), explicit paths, or a built-in character by name.
#pragma once

#include <string>

#include "core/character.hpp"

namespace marionette {

struct ModelSource {
    std::string prefix;                   // P: reads P.skel, P.obj, P.attach
    std::string skel, mesh, weights;      // explicit paths override the prefix's
    std::string builtin;                  // a built-in character's name
    bool rawWeights = false;              // keep the file's rows as they are (no normalization)

    // What the user typed as MODEL: a built-in name, or a prefix (a trailing .skel, .obj or
    // .attach is dropped, so tab-completed file names work too).
    static ModelSource fromArgument(const std::string& model);
    std::string describe() const;
};

// Throws InputError (file:line: what) for bad files and std::invalid_argument for a
// MODEL that names nothing.
CharacterPtr loadCharacter(const ModelSource& source);

}  // namespace marionette
