// The MODEL argument every subcommand shares: a prefix, explicit paths, or a built-in name.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "core/io/model_loader.hpp"

namespace marionette::cli {

struct ModelOptions {
    std::string model;
    std::string skel, mesh, weights;
    bool rawWeights = false;

    // required: MODEL (or the three paths) must be given; otherwise the default character is used.
    void add(CLI::App& cmd, bool required = true);
    ModelSource source() const;
    CharacterPtr load() const { return loadCharacter(source()); }
};

}  // namespace marionette::cli
