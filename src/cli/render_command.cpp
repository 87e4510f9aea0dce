// `marionette render MODEL [--pose POSE | --anim FILE --time T] -o OUT.png`: a picture of a posed
// character (or of several side by side, or of a scene file), drawn offscreen (EGL, Mesa's
// surfaceless platform: no display needed) by the viewer's renderer. With a video name
// (-o OUT.mp4, OUT.gif, OUT%04d.png) it plays MODEL's clip instead, or a scene file's
// clips, each at its instance's time_offset (render_video.hpp).
#include <cmath>
#include <cstdio>
#include <sstream>

#include "cli/commands.hpp"
#include "cli/model_options.hpp"
#include "cli/option_values.hpp"
#include "cli/psd_option.hpp"
#include "cli/render_video.hpp"
#include "cli/scene_source.hpp"
#include "core/anim/scene_player.hpp"
#include "core/io/number_format.hpp"
#include "core/io/image_file.hpp"
#include "core/scene/scene_bounds.hpp"
#include "render/color_modes.hpp"
#include "render/legend_image.hpp"
#include "render/offscreen_context.hpp"
#include "render/renderer.hpp"
#include "render/scene_view.hpp"

namespace marionette::cli {

namespace {
struct RenderArgs {
    SceneSource source;  // MODEL [MORE...] or S.scene, --pose/--anim, --method, --shadows, --reflection
    PsdOptions psd;
    VideoOptions video;
    std::string output, size = "800x800", camera, target, colors = "plain", joint, compare;
    std::vector<std::string> select;
    bool skeleton = false, withSkeleton = false, axes = false, noFloor = false, smooth = false, gpu = false;
    bool noLegend = false, noTextures = false;
    std::string texture;
    int samples = 4, quality = 92;
};

// YAW,PITCH[,DISTANCE]: degrees, degrees, scene units (validated by numberListValidator).
void applyCamera(const std::string& text, render::OrbitCamera& camera) {
    const std::vector<float> values = numbersOf(text);
    camera.yaw = values[0] * 3.14159265f / 180.0f;
    camera.pitch = std::clamp(values[1], -89.0f, 89.0f) * 3.14159265f / 180.0f;
    if (values.size() == 3) camera.distance = values[2];
}

// The legend beside the picture, if any: it takes its width out of the requested size, so
// the image is exactly --size, and at most this share of it (its text gets smaller first).
constexpr int kLegendMaxPercent = 40;
int legendMaxWidth(int imageWidth) { return imageWidth * kLegendMaxPercent / 100; }

// Empty when none is wanted, or when even its smallest text does not fit (then said, once).
render::Legend legendFor(const RenderArgs& args, const render::ViewOptions& options, const Character& character,
                         const Instance& instance, int width, int height) {
    // In the skeleton view only the joint spheres carry colors (their hues), so only the
    // joint legends apply there.
    const bool colorsShown = options.showMesh || render::colorModeInfo(options.colorMode).jointHues;
    if (args.noLegend || !colorsShown) return {};
    render::Legend legend = render::colorModeInfo(options.colorMode)
                                .legend({character, instance.positions(), options.effectiveHeatJoint(0), options.meshColor});
    const int panel = render::legendPanelWidth(legend, height, legendMaxWidth(width));
    if (panel > legendMaxWidth(width)) {
        std::fprintf(stderr, "marionette: warning: --size %dx%d leaves no room for the legend (%d pixels wide): drawn "
                             "without it (--no-legend leaves it out without this warning)\n", width, height, panel);
        return {};
    }
    return legend;
}

// --compare's methods: 2 to 4 ids of the method table, comma-separated. What is wrong with
// `list`, or empty when nothing is (the validator's message).
std::string compareMethodsError(const std::string& list) {
    std::stringstream in(list);
    std::string id;
    int count = 0;
    while (std::getline(in, id, ',')) {
        if (!findSkinningMethod(id)) {
            std::string ids;
            for (const std::string& i : skinningMethodIds()) ids += (ids.empty() ? "" : ", ") + i;
            return "'" + id + "' is not a skinning method (" + ids + ")";
        }
        ++count;
    }
    if (count < 2 || count > 4) return "'" + list + "': give 2 to 4 methods, e.g. lbs,dqs,cor,mush";
    return {};
}

// The methods of a list compareMethodsError let through.
std::vector<const SkinningMethod*> compareMethods(const std::string& validatedList) {
    std::vector<const SkinningMethod*> methods;
    std::stringstream in(validatedList);
    std::string id;
    while (std::getline(in, id, ',')) methods.push_back(findSkinningMethod(id));
    return methods;
}

// The character with one material, the image at `path`, on every part (render --texture).
CharacterPtr withTexture(const Character& c, const std::string& path) {
    if (!c.mesh.hasUvs())
        throw CLI::ValidationError("--texture", c.name + " has no texture coordinates (UVs) to put '" + path + "' on");
    auto out = std::make_shared<Character>(c);
    Material m;
    m.name = path;
    m.baseColorTexture = readImageFile(path);
    out->materials = {m};
    out->mesh.parts = {MeshPart{"all", 0, std::uint32_t(c.mesh.triangleCount()), 0}};
    return out;
}

// A scene file's video: every animated instance plays its clip at (scene time - time_offset),
// the others stay as they are. Without --to it plays from --from (0) until the last clip
// ends (the largest time_offset + duration); with --loop, for the longest clip's duration,
// one period of every clip that long, so the video loops seamlessly.
std::vector<float> sceneVideoTimes(const RenderArgs& args, const Scene& scene) {
    const std::string name = args.source.model.model;
    if (!sceneIsAnimated(scene)) {
        if (!args.video.toGiven())
            throw CLI::ValidationError("--to", name + " has no animated instance (none has an \"anim\"): give --to for how "
                                               "long a video of it lasts");
        return args.video.frameTimes(0.0f, false);
    }
    float end = sceneAnimationEnd(scene);
    if (args.source.pose.loop) {
        end = 0;
        for (const Instance& i : scene.instances)
            if (i.animation.clip) end = std::max(end, i.animation.clip->duration);
    } else if (!args.video.toGiven() && !(end > args.video.start())) {
        throw CLI::ValidationError("--to", "every clip of " + name + " has ended by " + shortest(args.video.start()) +
                                               " s (the last ends at " + shortest(end) + " s: its time_offset + duration); "
                                               "give --to");
    }
    return args.video.frameTimes(end, args.source.pose.loop);
}

void run(const RenderArgs& args) {
    const ImageSize size = imageSizeOf(args.size);
    const bool video = VideoOptions::isVideo(args.output);  // -o's validator let only images and videos through
    if (video && args.source.pose.timeGiven())
        throw CLI::ValidationError("--time", "a video plays the clip from --from to --to; --time picks a single pose for a picture");
    render::ViewOptions options;
    options.colorMode = render::findColorMode(args.colors)->mode;  // CLI11 checked the name against the table

    AssetCache cache;
    SceneSource source = args.source;
    source.playsClip = video;
    Scene scene = source.load(cache);
    render::applySceneSettings(scene.settings, options);
    if (scene.empty() && (!args.joint.empty() || !args.select.empty()))
        throw CLI::ValidationError("--joint", "the scene has no instance to pick joints on");
    const bool sceneFile = isSceneFile(args.source.model.model);
    const bool oneModel = scene.size() == 1 && !sceneFile;
    if (!oneModel && (!args.texture.empty() || args.psd.given()))
        throw CLI::ValidationError(!args.texture.empty() ? "--texture" : "--psd",
                                   "--texture and --psd are for one MODEL, not for several or a scene file");
    if (video && !oneModel && !sceneFile)
        throw CLI::ValidationError("--output", "a video plays one MODEL's clip or a scene file's clips; several MODELs "
                                               "side by side have none (put them in a .scene file, each with its \"anim\")");
    if (oneModel && !args.texture.empty()) {
        // The same instance (pose, method), on a copy of its character with the image as its material.
        Instance textured(withTexture(scene.instances[0].character(), args.texture), scene.instances[0].name);
        textured.method = scene.instances[0].method;
        textured.setPose(scene.instances[0].pose());
        scene.instances[0] = std::move(textured);
    }
    if (video && oneModel) {
        Instance& instance = scene.instances[0];
        const Asset& asset = cache.asset(args.source.model.spec());
        instance.animation = {args.source.pose.chooseClip(asset, instance.characterPtr()).clip, 0.0f, args.source.pose.loop};
    }
    if (oneModel) scene.instances[0].setCorrectives(args.psd.load(scene.instances[0].characterPtr()));
    const CharacterPtr character = scene.empty() ? nullptr : scene.instances[0].characterPtr();
    const std::vector<float> frameTimes =
        !video ? std::vector<float>{}
               : sceneFile ? sceneVideoTimes(args, scene) : args.video.frameTimes(sceneAnimationEnd(scene), args.source.pose.loop);
    const std::vector<const SkinningMethod*> panes =
        args.compare.empty() ? std::vector<const SkinningMethod*>{} : compareMethods(args.compare);

    if (!args.joint.empty()) {
        options.heatJoint = jointFromArgument(character->skeleton, args.joint, "--joint");
        options.selectedJoints.push_back({0, options.heatJoint});
    }
    for (const auto& s : args.select) options.selectedJoints.push_back({0, jointFromArgument(character->skeleton, s, "--select")});
    options.showMesh = !args.skeleton;
    options.showSkeleton = args.skeleton || args.withSkeleton;
    options.showAxes = args.axes;
    options.showFloor = options.showFloor && !args.noFloor;
    options.showTextures = !args.noTextures;
    options.shading = args.smooth ? render::Shading::Smooth : render::Shading::Flat;
    options.skinningDevice = args.gpu ? render::SkinningDevice::Gpu : render::SkinningDevice::Cpu;

    // The legend's panel comes out of the requested width: the image is exactly --size.
    const render::Legend legend =
        character ? legendFor(args, options, *character, scene.instances[0], size.width, size.height) : render::Legend{};
    const int width = size.width - render::legendPanelWidth(legend, size.height, legendMaxWidth(size.width));
    const int height = size.height;

    render::OffscreenContext context;
    render::OffscreenFramebuffer framebuffer(width, height, args.samples);
    render::Renderer renderer;

    // Frame the rest pose and the pose together: the character stays where it would be
    // unposed, and a raised limb still fits.
    const int views = panes.empty() ? 1 : static_cast<int>(panes.size());
    const render::Viewport first{0, 0, width / views, height};
    render::OrbitCamera camera = render::sceneCamera(scene, first.aspect());
    // A video frames every pose it plays (the rest pose is never shown in it), unless the
    // scene file places the camera itself: what it sets holds in every frame.
    if (video) {
        camera.frame(animationBounds(scene, frameTimes), first.aspect());
        render::applySceneCamera(scene.settings.camera, camera);
    }
    if (!args.camera.empty()) applyCamera(args.camera, camera);
    if (!args.target.empty()) {
        const std::vector<float> p = numbersOf(args.target);
        camera.target = Vec3(p[0], p[1], p[2]);
    }

    const auto picture = [&] {
        framebuffer.bind();
        // --compare: the same pose and camera under 2 to 4 methods, side by side, each pane
        // captioned (LBS's candy wrapper next to DQS, CoR, delta mush).
        for (int i = 0; i < views; ++i) {
            if (!panes.empty()) options.methodOverride = panes[i];
            const int x0 = i * width / views, x1 = (i + 1) * width / views;
            renderer.draw(scene, camera, options, {x0, 0, x1 - x0, height});
        }
        render::Image image = framebuffer.read();
        const int margin = std::max(4, height / 60);
        for (int i = 0; i < static_cast<int>(panes.size()); ++i)
            render::drawCaption(image, i * width / views + margin, margin, panes[i]->shortLabel);
        // The legend goes beside the picture, in the background's darker color, never over the
        // character. A video keeps the first frame's legend: every frame has the same size.
        return render::withLegend(image, legend, options.backgroundBottom, legendMaxWidth(size.width));
    };
    if (video) return writeVideo(args.output, scene, frameTimes, args.video.fps, picture);
    render::writeImage(args.output, picture(), args.quality);
}

// --camera's third number, the distance, must be positive.
CLI::Validator positiveDistance() {
    return CLI::Validator(
        [](std::string& text) -> std::string {
            const auto values = parseNumberList(text);
            if (values && values->size() == 3 && !((*values)[2] > 0.0f)) return "'" + text + "': the distance must be positive";
            return {};
        },
        "", "positive distance");
}

// -o: the type comes from the extension: an image, or a video (render_video.hpp).
CLI::Validator outputPath() {
    return CLI::Validator(
        [](std::string& path) -> std::string {
            if (render::isSupportedImagePath(path) || VideoOptions::isVideo(path)) return {};
            return "'" + path + "': the type comes from the extension: .png, .jpg or .jpeg, "
                   "or a video: .mp4, .gif, or numbered frames NAME%04d.png";
        },
        "", "image or video path");
}

// --compare: 2 to 4 methods of the table.
CLI::Validator methodList() {
    return CLI::Validator([](std::string& list) { return compareMethodsError(list); }, "", "methods");
}

}  // namespace

void addRenderCommand(CLI::App& app) {
    auto* cmd = app.add_subcommand("render", "Render a posed character, several side by side, or a scene file (.scene) to a "
                                             "PNG or JPEG, offscreen (no display needed)");
    auto args = std::make_shared<RenderArgs>();
    args->source.add(*cmd);
    args->video.add(*cmd);
    cmd->add_option("-o,--output", args->output,
                    "Output image: .png, .jpg or .jpeg; or a video of the clip (or of a scene file's clips): .mp4 (H.264), "
                    ".gif, or NAME%04d.png frames")
        ->required()
        ->check(outputPath());
    cmd->add_option("--size", args->size, "Image size WIDTHxHEIGHT (a legend, if any, is inside it)")
        ->capture_default_str()
        ->check(imageSizeValidator({1, 1}, 16384));
    cmd->add_flag("--skeleton", args->skeleton, "Draw the skeleton (joint spheres, bone boxes) instead of the mesh");
    cmd->add_flag("--with-skeleton", args->withSkeleton, "Draw the skeleton over the mesh");
    cmd->add_option("--camera", args->camera,
                    "YAW,PITCH[,DISTANCE]: orbit angles in degrees about the character (0,0 looks along -Z), "
                    "distance in model units (default: frame the character)")
        ->check(numberListValidator(2, 3, "YAW,PITCH[,DISTANCE]") & positiveDistance());
    cmd->add_option("--target", args->target, "X,Y,Z: the point the camera looks at (default: the character's center)")
        ->check(numberListValidator(3, 3, "X,Y,Z"));
    cmd->add_flag("--axes", args->axes, "Draw the world axes (X red, Y green, Z blue)");
    cmd->add_flag("--no-floor", args->noFloor, "Leave out the floor grid");
    cmd->add_flag("--smooth", args->smooth, "Smooth shading (default: flat, per-face normals)");
    cmd->add_flag("--no-textures", args->noTextures, "Draw every mesh in the plain clay color: no materials, no textures");
    cmd->add_option("--texture", args->texture, "An image (PNG, JPEG, ...) to put on the character instead of its materials "
                                                "(it needs texture coordinates)");
    cmd->add_option("--compare", args->compare,
                    "Methods side by side, 2 to 4 panes with the same pose and camera, each labeled: a comma list "
                    "(e.g. lbs,dqs,cor,mush; alone: lbs,dqs)")
        ->expected(0, 1)
        ->default_str("lbs,dqs")
        ->check(methodList());
    args->psd.add(*cmd);
    cmd->add_flag("--gpu", args->gpu, "Skin in the vertex shader instead of on the CPU");
    std::string colorsHelp = "Mesh colors:";
    for (const auto& m : render::colorModes()) colorsHelp += std::string(" ") + m.id + " (" + m.help + ");";
    colorsHelp.pop_back();
    cmd->add_option("--colors", args->colors, colorsHelp)->check(CLI::IsMember(render::colorModeIds()))->capture_default_str();
    cmd->add_option("--joint", args->joint, "The joint (name or index) for --colors heat; also highlighted");
    cmd->add_option("--select", args->select, "Joints (names or indices) to highlight in the skeleton view")->delimiter(',');
    cmd->add_flag("--no-legend", args->noLegend, "No legend beside the picture (by default one is added for --colors other than plain)");
    cmd->add_option("--samples", args->samples, "Multisampling: samples a pixel (1 = off)")->capture_default_str()->check(CLI::Range(1, 16));
    cmd->add_option("--quality", args->quality, "JPEG quality 1..100")->capture_default_str()->check(CLI::Range(1, 100));
    cmd->final_callback([args] { run(*args); });
}

}  // namespace marionette::cli
