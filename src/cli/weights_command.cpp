// `marionette weights MODEL -o OUT.attach`: automatic skinning weights by bone heat diffusion.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "cli/commands.hpp"
#include "cli/model_options.hpp"
#include "core/io/course/attach_reader.hpp"
#include "core/io/format_registry.hpp"
#include "core/io/rest_binding.hpp"
#include "core/weights/bone_heat.hpp"
#include "core/weights/weight_agreement.hpp"

namespace marionette::cli {

namespace {

struct WeightsArgs {
    ModelOptions model;
    std::string output, compare;
    BoneHeatOptions heat;
    bool progress = false;
};

// A bar on stderr, drawn only once the work has taken more than a moment, and only on a
// terminal unless forced (a log file would fill with carriage returns).
class ProgressBar {
public:
    explicit ProgressBar(bool forced)
        : enabled_(forced || isatty(STDERR_FILENO)), delaySeconds_(forced ? 0.0 : kDelaySeconds) {}
    ~ProgressBar() {
        if (drawn_) std::fputc('\n', stderr);
    }
    void update(float fraction) {
        if (!enabled_) return;
        const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
        if (elapsed < delaySeconds_ && fraction < 1.0f) return;
        if (!drawn_ && fraction >= 1.0f && elapsed < delaySeconds_) return;  // done before it was worth showing
        const int filled = static_cast<int>(fraction * kWidth + 0.5f);
        std::fprintf(stderr, "\rbone heat [%.*s%*s] %3d%%", filled, "##################################################",
                     kWidth - filled, "", static_cast<int>(fraction * 100.0f + 0.5f));
        std::fflush(stderr);
        drawn_ = true;
    }

private:
    using Clock = std::chrono::steady_clock;
    static constexpr double kDelaySeconds = 0.3;
    static constexpr int kWidth = 50;
    bool enabled_;
    double delaySeconds_;
    bool drawn_ = false;
    Clock::time_point start_ = Clock::now();
};

void run(const WeightsArgs& a) {
    AssetSpec spec = a.model.spec();
    spec.weightsOptional = true;  // bone heat needs only the skeleton and the mesh
    const AssetWriter* writer = findAssetWriter(a.output);
    const bool wholeCharacter = writer && std::string(writer->id) == "gltf";
    if (!wholeCharacter && lowerExtension(a.output) != ".attach")
        throw CLI::ValidationError("--output", "'" + a.output + "': .attach (the weights), or .glb or .gltf (the character with them)");
    // Bone heat needs the mesh where the skeleton's rest pose is: a file bound in another
    // pose (glTF, FBX) is rebound to its rest pose first (the skinned rest pose is the same).
    const CharacterPtr in = boundAtRest(loadCharacter(spec));
    if (!in->hasMesh()) throw std::invalid_argument(spec.describe() + ": no mesh to weight (give --mesh or a MODEL prefix)");
    ProgressBar bar(a.progress);
    BoneHeatOptions options = a.heat;
    options.progress = [&bar](float f) { bar.update(f); };
    // The .attach format has columns for file joints 1..N-1 only: file joint 0, whichever
    // joint that is, cannot be written, so it must get no weight before rows are normalized.
    // glTF keeps every joint's weights.
    if (!wholeCharacter) options.unweightedJoint = 0;
    const auto start = std::chrono::steady_clock::now();
    BoneHeatResult result = computeBoneHeatWeights(in->skeleton, in->mesh, options);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    bar.update(1.0f);
    if (wholeCharacter) {
        auto out = std::make_shared<Character>(*in);
        out->weights = result.weights;
        Asset asset;
        asset.source = spec.describe();
        asset.characters.push_back(std::move(out));
        writer->write(asset, a.output, {});
    } else {
        writeAttach(a.output, result.weights, in->skeleton.size());
    }

    const SkinWeights& w = result.weights;
    std::printf("wrote %s: %d vertices, %d joints, up to %d influences per vertex, computed in %.3f s\n",
                a.output.c_str(), w.vertexCount(), in->skeleton.size(), w.maxInfluences(), seconds);
    for (const auto& note : result.notes) std::printf("note: %s\n", note.c_str());
    if (result.unweightedBones > 0) {
        const Joint& first = in->skeleton.joint(0);
        std::printf("note: file joint 0 ('%s'%s) has no column in .attach, so it gets no weight: the %d vertices "
                    "nearest its bones follow the joints around them instead. To weight it, put a zero-length joint "
                    "on the first line of the .skel, as the course files do.\n",
                    first.name.c_str(), first.parent < 0 ? ", the root" : "", result.unweightedVertices);
    }
    if (!a.compare.empty()) {
        SkinWeights reference = readAttach(a.compare, in->skeleton.size(), in->mesh.vertexCount(),
                                             in->sources.skeleton, in->sources.mesh);
        normalizeRows(reference, static_cast<std::uint32_t>(in->skeleton.root()));
        const WeightAgreement agreement = compareWeights(result.weights, reference);
        std::printf("compared with %s: dominant joint agrees at %.1f%% of vertices, mean row distance %.3f\n",
                    a.compare.c_str(), 100.0f * agreement.dominantJointAgreement, agreement.meanRowDistance);
    }
}

}  // namespace

void addWeightsCommand(CLI::App& app) {
    auto* cmd = app.add_subcommand("weights", "Compute skinning weights automatically (bone heat diffusion) and write .attach");
    auto a = std::make_shared<WeightsArgs>();
    a->model.add(*cmd);
    cmd->add_option("-o,--output", a->output, "Output: .attach (the weights), or .glb/.gltf (the character with its new weights)")->required();
    cmd->add_option("--max-influences,-k", a->heat.maxInfluences,
                    "Keep at most this many joints per vertex (the limit `check` warns above, by default)")
        ->capture_default_str()
        ->check(CLI::Range(1, 1000));
    cmd->add_option("--min-weight", a->heat.minWeight, "Drop smaller weights (rows are renormalized)")
        ->capture_default_str()
        ->check(CLI::Range(0.0f, 0.5f));
    cmd->add_option("--leaf-bones", a->heat.leafBoneFraction,
                    "Length of a leaf joint's own bone, as a fraction of its incoming bone (0: leaves get no weight)")
        ->capture_default_str()
        ->check(CLI::Range(0.0f, 10.0f));
    cmd->add_option("--compare", a->compare, "Reference .attach to compare with (dominant joint agreement, row distance)");
    cmd->add_flag("--progress", a->progress, "Show the progress bar even when stderr is not a terminal");
    cmd->final_callback([a] { run(*a); });
}

}  // namespace marionette::cli
