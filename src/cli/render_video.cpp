#include "cli/render_video.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>

#include "cli/progress_bar.hpp"
#include "core/anim/scene_player.hpp"
#include "core/io/number_format.hpp"
#include "core/scene/scene_bounds.hpp"
#include "video/video_writer.hpp"

namespace marionette::cli {

void VideoOptions::add(CLI::App& cmd) {
    cmd.add_option("--fps", fps, "Video: frames a second")->capture_default_str()->check(CLI::Range(0.01, 1000.0));
    fromOption_ = cmd.add_option("--from", from, "Video: the first frame's time in seconds (default 0)");
    toOption_ = cmd.add_option("--to", to, "Video: the end's time in seconds (default: the clip's end; a scene file's: when its "
                                             "last clip ends)");
}

bool VideoOptions::isVideo(const std::string& output) { return video::outputKind(output) != video::OutputKind::None; }

std::vector<float> VideoOptions::frameTimes(float end, bool loop) const {
    const float t0 = fromOption_ && fromOption_->count() ? from : 0.0f;
    const float t1 = toOption_ && toOption_->count() ? to : end;
    if (!std::isfinite(t0) || !std::isfinite(t1)) throw CLI::ValidationError("--from/--to", "times must be finite");
    if (t1 < t0) throw CLI::ValidationError("--to", "the end (" + shortest(t1) + " s) is before the start (" + shortest(t0) + " s)");
    return videoFrameTimes(t0, t1, fps, loop);
}

std::vector<float> videoFrameTimes(float from, float to, double fps, bool loop) {
    const double span = double(to) - from;
    // A tolerance for spans that are whole frames in decimal but not in binary (1.2 s at 30 fps).
    const double frames = span * fps;
    const long n = loop ? std::max(1L, std::lround(std::ceil(frames - 1e-4))) : std::lround(std::floor(frames + 1e-4)) + 1;
    std::vector<float> times;
    times.reserve(static_cast<std::size_t>(n));
    for (long k = 0; k < n; ++k) times.push_back(static_cast<float>(from + k / fps));
    return times;
}

Bounds animationBounds(Scene& scene, const std::vector<float>& times) {
    ScenePlayer player;
    player.apply(scene, times.empty() ? 0.0f : times.front());
    Bounds b = scenePosedBounds(scene);
    const std::size_t step = std::max<std::size_t>(1, times.size() / 120);
    for (std::size_t i = 0; i < times.size(); i += step) {
        player.apply(scene, times[i]);
        b = merge(b, scenePosedBounds(scene));
    }
    if (!times.empty()) {
        player.apply(scene, times.back());
        b = merge(b, scenePosedBounds(scene));
    }
    return b;
}

void writeVideo(const std::string& output, Scene& scene, const std::vector<float>& times, double fps,
                const std::function<render::Image()>& draw) {
    ScenePlayer player;
    std::unique_ptr<video::VideoWriter> writer;  // opened at the first frame, whose size it takes
    int width = 0, height = 0;
    ProgressBar bar("render", static_cast<int>(times.size()), "frames");
    // Where the time goes: posing and drawing (sample, skin, GL, read back) or encoding.
    using Clock = std::chrono::steady_clock;
    Clock::duration drawing{}, encoding{};
    for (std::size_t i = 0; i < times.size(); ++i) {
        const auto t0 = Clock::now();
        player.apply(scene, times[i]);
        const render::Image image = draw();
        const auto t1 = Clock::now();
        if (!writer) {
            width = image.width, height = image.height;
            writer = std::make_unique<video::VideoWriter>(output, width, height, fps);
        }
        if (image.width != width || image.height != height) throw std::runtime_error(output + ": the frames changed size");
        writer->addFrame(image.rgba.data());
        drawing += t1 - t0;
        encoding += Clock::now() - t1;
        bar.update(static_cast<int>(i) + 1);
    }
    const auto t2 = Clock::now();
    writer->finish();
    encoding += Clock::now() - t2;
    char split[96];
    std::snprintf(split, sizeof split, ", drawing %.2f s, encoding %.2f s", std::chrono::duration<double>(drawing).count(),
                  std::chrono::duration<double>(encoding).count());
    bar.finish(split, " -> " + output);
}

}  // namespace marionette::cli
