// `marionette info MODEL`: what a character is made of.
#include <cstdio>
#include <limits>

#include "cli/commands.hpp"
#include "cli/model_options.hpp"
#include "core/skinning/cor_centers.hpp"

namespace marionette::cli {

namespace {

void printInfo(const Asset& asset, const Character& c) {
    const Skeleton& s = c.skeleton;
    std::printf("character: %s\n", c.name.c_str());
    std::printf("format: %s\n", asset.format.c_str());
    for (const auto& fact : asset.facts) std::printf("%s\n", fact.c_str());
    std::printf("joints: %d (root %d)\n", s.size(), s.root());
    std::printf("%5s  %-16s %6s  %32s  %32s\n", "index", "name", "parent", "local translation", "rest world position");
    for (int j = 0; j < s.size(); ++j) {
        const Joint& jt = s.joint(j);
        const Vec3 t = jt.rest.translation;
        const Vec3 w = s.restWorld(j).translation();
        std::printf("%5d  %-16s %6d  %10.6f %10.6f %10.6f  %10.6f %10.6f %10.6f\n", j, jt.name.c_str(), jt.parent,
                    t.x(), t.y(), t.z(), w.x(), w.y(), w.z());
    }
    if (!c.hasMesh()) {
        std::printf("mesh: none (a skeleton only)\n");
        for (const auto& warning : c.warnings) std::printf("warning: %s\n", warning.c_str());
        return;
    }
    std::printf("vertices: %d\n", c.mesh.vertexCount());
    std::printf("triangles: %d\n", c.mesh.triangleCount());

    const SkinWeights& w = c.weights;
    int minInf = std::numeric_limits<int>::max(), maxInf = 0;
    double meanInf = 0.0;
    float minSum = std::numeric_limits<float>::infinity(), maxSum = -minSum;
    for (int v = 0; v < w.vertexCount(); ++v) {
        const int n = w.influenceCount(v);
        minInf = std::min(minInf, n);
        maxInf = std::max(maxInf, n);
        meanInf += n;
        const float sum = w.rowSum(v);
        minSum = std::min(minSum, sum);
        maxSum = std::max(maxSum, sum);
    }
    if (w.vertexCount() > 0) meanInf /= w.vertexCount();
    else minInf = 0, minSum = maxSum = 0.0f;
    std::printf("influences per vertex: min %d, mean %.3f, max %d\n", minInf, meanInf, maxInf);
    std::printf("weight row sums (as in the file): min %.6f, max %.6f\n", minSum, maxSum);
    // CoR's centers, from the weights as every other command skins with them (normalized).
    Character skinned = c;
    normalizeRows(skinned.weights, static_cast<std::uint32_t>(std::max(s.root(), 0)));
    const CorCenters& cor = corData(skinned)->centers;
    std::printf("cor: %d of %d vertices fall back to LBS (%d moved by one joint, where LBS is exact)\n", cor.fallbackCount,
                c.mesh.vertexCount(), cor.singleJointCount);
    for (const auto& warning : c.warnings) std::printf("warning: %s\n", warning.c_str());
}

}  // namespace

void addInfoCommand(CLI::App& app) {
    auto* cmd = app.add_subcommand("info", "Print a character's joints, mesh size and weight statistics");
    auto opts = std::make_shared<ModelOptions>();
    opts->add(*cmd);
    cmd->final_callback([opts] {
        AssetSpec spec = opts->spec();
        spec.rawWeights = true;  // row sums are reported as the file has them
        const Asset asset = loadAsset(spec);
        printInfo(asset, *pickCharacter(asset, spec));
    });
}

}  // namespace marionette::cli
