// `render` with a video output (video/video_writer.hpp picks the kind from the name):
//
//     marionette render MODEL --anim FILE [--clip C] [--fps 30] [--from T0] [--to T1] -o OUT.mp4|OUT.gif|OUT%04d.png
//
// The scene plays from T0 to T1 (default: 0 to the end of its motion, the clip's whole
// duration), one frame every 1/fps: frames at T0 + k/fps. A clamped clip's last frame is T1
// itself; with --loop the last frame is the one before T1 (T1 would repeat T0), so the
// video loops seamlessly. The camera frames every pose of the span, and stays put.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

#include "core/scene/scene.hpp"
#include "render/image.hpp"

namespace marionette::cli {

struct VideoOptions {
    double fps = 30;
    float from = 0, to = 0;

    void add(CLI::App& cmd);
    // True when `output` names a video or numbered frames.
    static bool isVideo(const std::string& output);
    // The frame times for a scene whose motion ends at `end`.
    std::vector<float> frameTimes(float end, bool loop) const;
    bool toGiven() const { return toOption_ && toOption_->count() > 0; }
    // The first frame's time: --from, else 0.
    float start() const { return fromOption_ && fromOption_->count() ? from : 0.0f; }

private:
    CLI::Option *fromOption_ = nullptr, *toOption_ = nullptr;
};

// The frame times from `from` to `to` at `fps` (see above).
std::vector<float> videoFrameTimes(float from, float to, double fps, bool loop);

// The bounds of every pose the animated scene takes at `times` (a sample of them), for a
// camera that does not move.
Bounds animationBounds(Scene& scene, const std::vector<float>& times);

// Plays `scene` at each time, asks `draw` for the picture, and writes it to `output` with a
// progress bar on stderr.
void writeVideo(const std::string& output, Scene& scene, const std::vector<float>& times, double fps,
                const std::function<render::Image()>& draw);

}  // namespace marionette::cli
