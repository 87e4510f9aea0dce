// `marionette render MODEL [--pose POSE | --anim FILE --time T] -o OUT.png`: a picture of a posed
// character (or of several side by side, or of a scene file), drawn offscreen (EGL, Mesa's
// surfaceless platform: no display needed) by the viewer's renderer. With a video name
// (-o OUT.mp4, OUT.gif, OUT%04d.png) it plays MODEL's clip instead (render_video.hpp).
#include <cmath>
#include <cstdio>
#include <sstream>

#include "cli/commands.hpp"
#include "cli/model_options.hpp"
#include "cli/psd_option.hpp"
#include "cli/render_video.hpp"
#include "cli/scene_source.hpp"
#include "core/anim/scene_player.hpp"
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

void parseSize(const std::string& text, int& width, int& height) {
    char x = 0, extra = 0;
    std::istringstream in(text);
    if (!(in >> width >> x >> height) || (x != 'x' && x != 'X') || (in >> extra) || width < 1 || height < 1 ||
        width > 16384 || height > 16384)
        throw CLI::ValidationError("--size", "'" + text + "' is not WIDTHxHEIGHT with each 1..16384 (e.g. 800x600)");
}

// YAW,PITCH[,DISTANCE]: degrees, degrees, scene units.
void applyCamera(const std::string& text, render::OrbitCamera& camera) {
    std::istringstream in(text);
    float values[3] = {0, 0, 0};
    int count = 0;
    std::string field;
    while (std::getline(in, field, ',')) {
        std::size_t used = 0;
        float v = 0;
        try {
            v = std::stof(field, &used);
        } catch (const std::exception&) {
            used = 0;
        }
        if (count == 3 || used == 0 || used != field.size() || !std::isfinite(v))
            throw CLI::ValidationError("--camera", "'" + text + "' is not YAW,PITCH[,DISTANCE] (degrees, degrees, units)");
        values[count++] = v;
    }
    if (count < 2) throw CLI::ValidationError("--camera", "'" + text + "' is not YAW,PITCH[,DISTANCE]");
    camera.yaw = values[0] * 3.14159265f / 180.0f;
    camera.pitch = std::clamp(values[1], -89.0f, 89.0f) * 3.14159265f / 180.0f;
    if (count == 3) {
        if (values[2] <= 0) throw CLI::ValidationError("--camera", "the distance must be positive");
        camera.distance = values[2];
    }
}

// X,Y,Z: the point the camera orbits and looks at.
Vec3 parseTarget(const std::string& text) {
    std::istringstream in(text);
    Vec3 p;
    char comma1 = 0, comma2 = 0, extra = 0;
    if (!(in >> p.x() >> comma1 >> p.y() >> comma2 >> p.z()) || comma1 != ',' || comma2 != ',' || (in >> extra) ||
        !p.allFinite())
        throw CLI::ValidationError("--target", "'" + text + "' is not X,Y,Z");
    return p;
}

// --compare's methods: 2 to 4 ids of the method table, comma-separated.
std::vector<const SkinningMethod*> compareMethods(const std::string& list) {
    std::vector<const SkinningMethod*> methods;
    std::stringstream in(list);
    std::string id;
    while (std::getline(in, id, ',')) {
        const SkinningMethod* m = findSkinningMethod(id);
        if (!m) throw CLI::ValidationError("--compare", "'" + id + "' is not a skinning method (" + [] {
            std::string ids;
            for (const std::string& i : skinningMethodIds()) ids += (ids.empty() ? "" : ", ") + i;
            return ids;
        }() + ")");
        methods.push_back(m);
    }
    if (methods.size() < 2 || methods.size() > 4)
        throw CLI::ValidationError("--compare", "'" + list + "': give 2 to 4 methods, e.g. lbs,dqs,cor,mush");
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

void run(const RenderArgs& args) {
    int width = 0, height = 0;
    parseSize(args.size, width, height);
    const bool video = VideoOptions::isVideo(args.output);
    if (!video && !render::isSupportedImagePath(args.output))
        throw CLI::ValidationError("--output", "'" + args.output + "': the type comes from the extension: .png, .jpg or .jpeg, "
                                   "or a video: .mp4, .gif, or numbered frames NAME%04d.png");
    render::ViewOptions options;
    options.colorMode = render::findColorMode(args.colors)->mode;  // CLI11 checked the name against the table

    AssetCache cache;
    Scene scene = args.source.load(cache);
    render::applySceneSettings(scene.settings, options);
    if (scene.empty() && (!args.joint.empty() || !args.select.empty()))
        throw CLI::ValidationError("--joint", "the scene has no instance to pick joints on");
    const bool oneModel = scene.size() == 1 && !isSceneFile(args.source.model.model);
    if (!oneModel && (!args.texture.empty() || args.psd.given() || video))
        throw CLI::ValidationError(!args.texture.empty() ? "--texture" : args.psd.given() ? "--psd" : "--output",
                                   "--texture, --psd and videos are for one MODEL, not for several or a scene file");
    if (oneModel && !args.texture.empty()) {
        // The same instance (pose, method), on a copy of its character with the image as its material.
        Instance textured(withTexture(scene.instances[0].character(), args.texture), scene.instances[0].name);
        textured.method = scene.instances[0].method;
        textured.setPose(scene.instances[0].pose());
        scene.instances[0] = std::move(textured);
    }
    if (video && args.source.pose.timeGiven())
        throw CLI::ValidationError("--time", "a video plays the clip from --from to --to; --time picks a single pose for a picture");
    if (video) {
        Instance& instance = scene.instances[0];
        const Asset& asset = cache.asset(args.source.model.spec());
        instance.animation = {args.source.pose.chooseClip(asset, instance.characterPtr()).clip, 0.0f, args.source.pose.loop};
    }
    if (oneModel) scene.instances[0].setCorrectives(args.psd.load(scene.instances[0].characterPtr()));
    const CharacterPtr character = scene.empty() ? nullptr : scene.instances[0].characterPtr();
    const std::vector<float> frameTimes = video ? args.video.frameTimes(sceneAnimationEnd(scene), args.source.pose.loop) : std::vector<float>{};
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

    render::OffscreenContext context;
    render::OffscreenFramebuffer framebuffer(width, height, args.samples);
    render::Renderer renderer;

    // Frame the rest pose and the pose together: the character stays where it would be
    // unposed, and a raised limb still fits.
    const int views = panes.empty() ? 1 : static_cast<int>(panes.size());
    const render::Viewport first{0, 0, width / views, height};
    render::OrbitCamera camera = render::sceneCamera(scene, first.aspect());
    // A video frames every pose it plays (the rest pose is never shown in it).
    if (video) camera.frame(animationBounds(scene, frameTimes), first.aspect());
    if (!args.camera.empty()) applyCamera(args.camera, camera);
    if (!args.target.empty()) camera.target = parseTarget(args.target);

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
        // The legend goes beside the picture, in the background's darker color, never over the character.
        // In the skeleton view only the joint spheres carry colors (their hues), so only the
        // joint legends apply there.
        const bool colorsShown = options.showMesh || render::colorModeInfo(options.colorMode).jointHues;
        if (!args.noLegend && colorsShown && character)
            image = render::withLegend(
                image,
                render::colorModeInfo(options.colorMode)
                    .legend({*character, scene.instances[0].positions(), options.effectiveHeatJoint(0), options.meshColor}),
                options.backgroundBottom);
        return image;
    };
    if (video) return writeVideo(args.output, scene, frameTimes, args.video.fps, picture);
    render::writeImage(args.output, picture(), args.quality);
}
}  // namespace

void addRenderCommand(CLI::App& app) {
    auto* cmd = app.add_subcommand("render", "Render a posed character, several side by side, or a scene file (.scene) to a "
                                             "PNG or JPEG, offscreen (no display needed)");
    auto args = std::make_shared<RenderArgs>();
    args->source.add(*cmd);
    args->video.add(*cmd);
    cmd->add_option("-o,--output", args->output,
                    "Output image: .png, .jpg or .jpeg; or a video of the clip: .mp4 (H.264), .gif, or NAME%04d.png frames")
        ->required();
    cmd->add_option("--size", args->size, "Image size WIDTHxHEIGHT")->capture_default_str();
    cmd->add_flag("--skeleton", args->skeleton, "Draw the skeleton (joint spheres, bone boxes) instead of the mesh");
    cmd->add_flag("--with-skeleton", args->withSkeleton, "Draw the skeleton over the mesh");
    cmd->add_option("--camera", args->camera,
                    "YAW,PITCH[,DISTANCE]: orbit angles in degrees about the character (0,0 looks along -Z), "
                    "distance in model units (default: frame the character)");
    cmd->add_option("--target", args->target, "X,Y,Z: the point the camera looks at (default: the character's center)");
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
        ->default_str("lbs,dqs");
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
