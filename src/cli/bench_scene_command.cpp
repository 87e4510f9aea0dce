// `marionette bench scene MODEL --instances 1,10,100`: the cost of a frame of a scene of
// N instances of one character, each with a pose of its own that changes every frame, as
// the viewer plays them. Per frame, on the CPU: setting the poses, forward kinematics
// (once per instance), and draw submission (the renderer's calls, GPU skinning by
// default: only each instance's joint matrices are uploaded); then on the "GPU" the time
// until glFinish returns. Under llvmpipe the GPU is the CPU too: its vertex and fragment
// work shows partly in submission and partly in the finish; --noop runs Mesa's no-op
// driver instead, which draws nothing, to show the CPU's own cost. An empty scene (the
// background and nothing else) is the baseline, measured in the same run.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <malloc.h>
#include <sstream>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/model_options.hpp"
#include "core/io/asset_spec.hpp"
#include "core/scene/scene_bounds.hpp"
#include "render/offscreen_context.hpp"
#include "render/renderer.hpp"
#include "render/scene_view.hpp"

namespace marionette::cli {

namespace {

struct SceneBenchArgs {
    std::string model = "humanoid";
    std::vector<int> counts{1, 10, 100};
    int frames = 60;
    std::string size = "800x600";
    bool cpuSkinning = false, noShadows = false, reflection = false, noop = false, json = false;
};

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[v.size() / 2];
}

// Bytes allocated on the heap right now (glibc).
double heapBytes() { return double(mallinfo2().uordblks); }

std::string kilobytes(double bytes) {
    char text[32];
    std::snprintf(text, sizeof text, "%.1f", bytes / 1024.0);
    return text;
}

// A cycle of poses: every joint swinging on its own phase, as a clip would turn them.
std::vector<Pose> poseCycle(const Character& c, int count) {
    std::vector<Pose> poses;
    for (int k = 0; k < count; ++k) {
        Pose p = Pose::rest(c.skeleton);
        const float t = 6.2831853f * float(k) / float(count);
        for (int j = 0; j < p.size(); ++j)
            setJointEuler(c.skeleton, p, j, Vec3(0.3f * std::sin(t + 0.7f * j), 0.2f * std::cos(t + 1.3f * j), 0.25f * std::sin(2 * t + j)));
        poses.push_back(std::move(p));
    }
    return poses;
}

// n instances on a square grid, a bounding box and a half apart.
Scene gridScene(const CharacterPtr& c, int n) {
    Scene s;
    if (n == 0) return s;
    Instance probe(c);
    const Bounds b = restBounds(probe);
    const float step = 1.5f * std::max(b.max.x() - b.min.x(), b.max.z() - b.min.z());
    const int side = int(std::ceil(std::sqrt(double(n))));
    for (int i = 0; i < n; ++i) {
        Instance& inst = s.instances.emplace_back(c);
        inst.placement.position = Vec3(step * float(i % side - (side - 1) * 0.5f), 0, step * float(i / side - (side - 1) * 0.5f));
    }
    return s;
}

struct Timing {
    int instances;
    double poseMs, fkMs, submitMs, finishMs, frameMs, bytesPerInstance;
};

void runSceneBench(const SceneBenchArgs& a) {
    int width = 0, height = 0;
    char x = 0;
    std::istringstream in(a.size);
    if (!(in >> width >> x >> height) || x != 'x' || width < 1 || height < 1 || width > 8192 || height > 8192)
        throw CLI::ValidationError("--size", "'" + a.size + "' is not WIDTHxHEIGHT");
    const CharacterPtr character = loadCharacter(AssetSpec::fromArgument(a.model));
    const std::vector<Pose> poses = poseCycle(*character, 48);

    // Mesa's no-op driver accepts every GL call and draws nothing: what is left is the
    // CPU's own cost (ours and the GL state tracker's), without llvmpipe's rasterizing.
    if (a.noop) setenv("GALLIUM_NOOP", "1", 1);
    render::OffscreenContext context;
    render::OffscreenFramebuffer framebuffer(width, height, 1);
    render::Renderer renderer;
    render::ViewOptions options;
    options.skinningDevice = a.cpuSkinning ? render::SkinningDevice::Cpu : render::SkinningDevice::Gpu;
    options.showShadows = !a.noShadows;
    options.showReflection = a.reflection;
    const render::Viewport viewport{0, 0, width, height};

    std::vector<int> counts{0};  // the empty scene: the baseline
    for (int n : a.counts) counts.push_back(n);
    std::vector<Timing> results;
    for (int n : counts) {
        // What an instance costs in memory: the scene built, posed and through forward
        // kinematics (and CPU skinning when that is asked for), before anything is drawn.
        const double before = heapBytes();
        Scene scene = gridScene(character, n);
        for (int i = 0; i < scene.size(); ++i) {
            scene.instances[i].setPose(poses[std::size_t(7 * i) % poses.size()]);
            scene.instances[i].skinTransforms();
            if (a.cpuSkinning) scene.instances[i].positions();
        }
        const double perInstance = n > 0 ? (heapBytes() - before) / n : 0.0;
        const render::OrbitCamera camera = render::sceneCamera(scene, viewport.aspect());
        std::vector<double> pose, fk, submit, finish, frame;
        for (int f = -5; f < a.frames; ++f) {  // five frames of warm-up
            const auto start = Clock::now();
            for (int i = 0; i < scene.size(); ++i) scene.instances[i].setPose(poses[std::size_t(f + 5 + 7 * i) % poses.size()]);
            const double tPose = msSince(start);
            auto t = Clock::now();
            for (const Instance& i : scene.instances) i.skinTransforms();
            const double tFk = msSince(t);
            t = Clock::now();
            renderer.draw(scene, camera, options, viewport);
            const double tSubmit = msSince(t);
            t = Clock::now();
            renderer.finish();
            const double tFinish = msSince(t);
            if (f < 0) continue;
            pose.push_back(tPose), fk.push_back(tFk), submit.push_back(tSubmit), finish.push_back(tFinish);
            frame.push_back(msSince(start));
        }
        results.push_back({n, median(pose), median(fk), median(submit), median(finish), median(frame), perInstance});
    }

    std::printf("bench scene: %s (%d joints, %d vertices), %s skinning, shadows %s, reflection %s, %dx%d, %d frames\n",
                character->name.c_str(), character->skeleton.size(), character->mesh.vertexCount(),
                a.cpuSkinning ? "CPU" : "GPU", options.showShadows ? "on" : "off", options.showReflection ? "on" : "off",
                width, height, a.frames);
    std::printf("  %s\n", renderer.glDescription().c_str());
    std::printf("  %9s %9s %9s %9s %11s %9s %9s %9s %12s\n", "instances", "pose ms", "FK ms", "submit ms", "CPU ms/frame",
                "finish ms", "frame ms", "frames/s", "KB/instance");
    for (const Timing& t : results)
        std::printf("  %9d %9.3f %9.3f %9.3f %11.3f %9.3f %9.3f %9.1f %12s\n", t.instances, t.poseMs, t.fkMs, t.submitMs,
                    t.poseMs + t.fkMs + t.submitMs, t.finishMs, t.frameMs, 1000.0 / t.frameMs,
                    t.bytesPerInstance > 0 ? kilobytes(t.bytesPerInstance).c_str() : "-");
    std::printf("  (medians; instances 0 is the baseline: background and nothing else; KB/instance: heap memory "
                "the posed scene adds, per instance, before drawing)\n");
    if (a.json) {
        std::printf("{\"model\":\"%s\",\"skinning\":\"%s\",\"rows\":[", character->name.c_str(), a.cpuSkinning ? "cpu" : "gpu");
        for (std::size_t k = 0; k < results.size(); ++k) {
            const Timing& t = results[k];
            std::printf("%s{\"instances\":%d,\"fk_ms\":%.4f,\"submit_ms\":%.4f,\"cpu_ms\":%.4f,\"frame_ms\":%.4f,\"fps\":%.2f}",
                        k ? "," : "", t.instances, t.fkMs, t.submitMs, t.poseMs + t.fkMs + t.submitMs, t.frameMs,
                        1000.0 / t.frameMs);
        }
        std::printf("]}\n");
    }
}

}  // namespace

void addBenchSceneCommand(CLI::App& bench) {
    auto* cmd = bench.add_subcommand("scene", "Time a frame of a scene of N instances, each posed anew every frame "
                                              "(forward kinematics, draw submission, GPU), offscreen");
    auto a = std::make_shared<SceneBenchArgs>();
    cmd->add_option("MODEL", a->model, "The character every instance shows")->capture_default_str();
    cmd->add_option("--instances,-n", a->counts, "Scene sizes to time")->delimiter(',')->check(CLI::Range(1, 100000));
    cmd->add_option("--frames", a->frames, "Timed frames per scene size")->check(CLI::Range(1, 100000))->capture_default_str();
    cmd->add_option("--size", a->size, "Image size WIDTHxHEIGHT")->capture_default_str();
    cmd->add_flag("--cpu-skinning", a->cpuSkinning, "Skin on the CPU (default: GPU skinning)");
    cmd->add_flag("--no-shadows", a->noShadows, "Without the floor's shadows");
    cmd->add_flag("--reflection", a->reflection, "With the floor's reflection");
    cmd->add_flag("--noop", a->noop, "Through Mesa's no-op driver (GALLIUM_NOOP): the CPU's own cost, nothing drawn");
    cmd->add_flag("--json", a->json, "End with one JSON line");
    cmd->final_callback([a] { runSceneBench(*a); });
}

}  // namespace marionette::cli
