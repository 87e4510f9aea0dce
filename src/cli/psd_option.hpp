// --psd FILE: pose-space correctives (core/psd) on top of whichever skinning method a
// command uses (pose, render, view, metrics, sweep).
#pragma once

#include <CLI/CLI.hpp>
#include <memory>
#include <string>

#include "core/psd/pose_space_deformer.hpp"

namespace marionette::cli {

struct PsdOptions {
    std::string path;

    void add(CLI::App& cmd);
    bool given() const { return !path.empty(); }
    // The file's examples for `character`, or null without --psd. Throws InputError.
    PoseSpaceDeformerPtr load(const CharacterPtr& character) const;
    // For messages and titles: " + arm.psd", or "".
    std::string describe() const { return path.empty() ? "" : " + " + path; }
};

}  // namespace marionette::cli
