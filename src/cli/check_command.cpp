// `marionette check MODEL`: a linter for rigs. Exit status 0 when nothing serious was
// found, 2 when something was (see core/rig_check.hpp for which findings are serious), 1
// when the model cannot be read at all.
#include <cstdio>

#include "cli/commands.hpp"
#include "cli/exit_status.hpp"
#include "cli/model_options.hpp"
#include "core/rig/rig_check.hpp"

namespace marionette::cli {

namespace {

struct CheckArgs {
    ModelOptions model;
    RigCheckOptions rig;
};

const char* label(Severity s) {
    switch (s) {
        case Severity::Serious: return "serious";
        case Severity::Warning: return "warning";
        case Severity::Note: return "note";
    }
    return "";
}

void run(const CheckArgs& a) {
    AssetSpec src = a.model.spec();
    src.rawWeights = true;  // the rows as the file has them: the loader's normalization would hide problems
    const CharacterPtr c = loadCharacter(src);
    const std::vector<RigFinding> findings = checkRig(*c, a.rig);
    std::printf("%s: %d joints, %d vertices, %d triangles\n", src.describe().c_str(), c->skeleton.size(),
                c->mesh.vertexCount(), c->mesh.triangleCount());
    for (Severity s : {Severity::Serious, Severity::Warning, Severity::Note})
        for (const auto& f : findings)
            if (f.severity == s) std::printf("%s: %s\n", label(s), f.what.c_str());
    const int serious = countSeverity(findings, Severity::Serious);
    const int warnings = countSeverity(findings, Severity::Warning), notes = countSeverity(findings, Severity::Note);
    std::printf("%d serious, %d warning%s, %d note%s\n", serious, warnings, warnings == 1 ? "" : "s", notes,
                notes == 1 ? "" : "s");
    std::fflush(stdout);
    if (serious > 0) throw CLI::RuntimeError(kExitCheckSerious);
}

}  // namespace

void addCheckCommand(CLI::App& app) {
    auto* cmd = app.add_subcommand("check", "Lint a rig: bad weight rows, unused joints, degenerate bones and triangles, "
                                            "tearing duplicates. Exit 2 when something serious is found");
    auto a = std::make_shared<CheckArgs>();
    a->model.add(*cmd);
    cmd->add_option("--max-influences,-k", a->rig.maxInfluences, "Warn about vertices with more influences than this (the limit `weights` keeps to, by default)")
        ->capture_default_str()
        ->check(CLI::Range(1, 1000));
    cmd->add_option("--sum-tolerance", a->rig.sumTolerance, "How far from 1 a weight row may sum")
        ->capture_default_str()
        ->check(CLI::Range(0.0f, 1.0f));
    cmd->final_callback([a] { run(*a); });
}

}  // namespace marionette::cli
