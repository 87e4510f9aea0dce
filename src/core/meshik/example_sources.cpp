#include "core/meshik/example_sources.hpp"

#include <cmath>
#include <stdexcept>

#include "core/anim/clip_edit.hpp"
#include "core/anim/clip_evaluation.hpp"
#include "core/anim/sampling_job.hpp"
#include "core/error.hpp"
#include "core/io/number_format.hpp"
#include "core/io/obj/obj_reader.hpp"
#include "core/scene/instance.hpp"

namespace marionette::meshik {

void checkSameConnectivity(const Mesh& rest, const std::string& restSource, const Mesh& example,
                           const std::string& exampleSource) {
    if (example.vertexCount() != rest.vertexCount())
        throw InputError(exampleSource, 0,
                         "has " + std::to_string(example.vertexCount()) + " vertices, the rest mesh (" + restSource +
                             ") has " + std::to_string(rest.vertexCount()) +
                             ": an example must be a deformed copy of the rest mesh");
    if (example.triangleCount() != rest.triangleCount())
        throw InputError(exampleSource, 0,
                         "has " + std::to_string(example.triangleCount()) + " triangles, the rest mesh (" + restSource +
                             ") has " + std::to_string(rest.triangleCount()) +
                             ": an example must be a deformed copy of the rest mesh");
    for (int t = 0; t < rest.triangleCount(); ++t) {
        const Triangle& a = example.triangles[t];
        const Triangle& b = rest.triangles[t];
        if (a != b)
            throw InputError(exampleSource, 0,
                             "triangle " + std::to_string(t) + " is " + std::to_string(a[0]) + " " +
                                 std::to_string(a[1]) + " " + std::to_string(a[2]) +
                                 " (0-based vertices), in the rest mesh (" + restSource + ") it is " +
                                 std::to_string(b[0]) + " " + std::to_string(b[1]) + " " + std::to_string(b[2]) +
                                 ": an example must have the rest mesh's triangles");
    }
    for (int v = 0; v < example.vertexCount(); ++v)
        if (!example.positions[v].allFinite())
            throw InputError(exampleSource, 0, "vertex " + std::to_string(v) + " is not finite");
}

std::vector<ExampleMesh> examplesFromObjFiles(const Mesh& rest, const std::string& restSource,
                                              std::span<const std::string> paths) {
    std::vector<ExampleMesh> out;
    out.reserve(paths.size());
    for (const std::string& path : paths) {
        Mesh mesh = readObj(path);
        checkSameConnectivity(rest, restSource, mesh, path);
        out.push_back({path, std::move(mesh.positions)});
    }
    return out;
}

std::vector<ExampleMesh> examplesFromPoses(const CharacterPtr& character, std::span<const Pose> poses,
                                           const std::vector<std::string>& names, const SkinningMethod& method) {
    if (!character->hasMesh()) throw std::invalid_argument(character->name + ": no mesh to pose");
    std::vector<ExampleMesh> out;
    out.reserve(poses.size());
    Instance instance(character);
    instance.method = &method;
    for (std::size_t i = 0; i < poses.size(); ++i) {
        instance.setPose(poses[i]);
        const std::string name = i < names.size() && !names[i].empty() ? names[i] : "pose " + std::to_string(i + 1);
        out.push_back({name, instance.positions()});
    }
    return out;
}

std::vector<ExampleMesh> examplesFromClip(const CharacterPtr& character, const ClipPtr& clip,
                                          std::span<const float> times, bool loop, const SkinningMethod& method) {
    if (!clip) throw std::invalid_argument("no clip to take examples from");
    if (times.empty()) throw std::invalid_argument("clip '" + clip->name + "': no frame times to take examples at");
    for (float t : times)
        if (!std::isfinite(t)) throw std::invalid_argument("clip '" + clip->name + "': a frame time is not finite");
    if (!character->hasMesh()) throw std::invalid_argument(character->name + ": no mesh to pose");
    // The sampler checks that the clip fits the skeleton (every track's joint is one of its joints).
    ClipSampler sampler(clip, character->skeleton);
    std::vector<Pose> poses(times.size());
    std::vector<std::string> names;
    for (std::size_t i = 0; i < times.size(); ++i) {
        sampler.sample(clipTime(times[i], clip->duration, loop), poses[i]);
        names.push_back(clip->name + " at " + shortest(times[i]) + " s");
    }
    return examplesFromPoses(character, poses, names, method);
}

std::vector<float> clipKeyFrameTimes(const Clip& clip) { return keyTimes(clip); }

std::vector<float> evenlySpacedFrameTimes(const Clip& clip, int count) {
    if (count < 1) throw std::invalid_argument("the number of frames must be at least 1");
    if (count == 1 || !(clip.duration > 0.0f)) return {0.0f};
    std::vector<float> out(count);
    for (int i = 0; i < count; ++i) out[i] = clip.duration * float(i) / float(count - 1);
    out.back() = clip.duration;  // exactly the end, whatever the rounding
    return out;
}

}  // namespace marionette::meshik
