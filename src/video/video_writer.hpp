// Writing rendered frames as a video, through FFmpeg's libraries (libavcodec, libavformat,
// libswscale). No GL here: frames come in as RGBA bytes, rows top to bottom.
//
// The output's name picks the kind:
//   OUT.mp4             H.264 (yuv420p; an odd width or height loses its last column or row)
//   OUT.gif             GIF with one palette optimized for all the frames (median cut), looping
//   OUT%04d.png         numbered PNG frames, OUT0000.png, OUT0001.png, ... (any %0Nd)
//
// Nothing appears at the output's name until finish() succeeds: a video is written to a
// temporary file beside it and renamed at the end; numbered frames are each written
// atomically, and a writer destroyed before finish() (an error, an exception) removes
// whatever it had written. No half-written video is ever left behind.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

namespace marionette::video {

enum class OutputKind { None, Mp4, Gif, PngFrames };

// What `path` names: a video by its extension (case-insensitive), numbered frames by a
// single %d or %0Nd in a .png name; None for anything else.
OutputKind outputKind(const std::string& path);
// "OUT%04d.png", 12 -> "OUT0012.png".
std::string frameFileName(const std::string& pattern, int frame);

class VideoWriter {
public:
    // Throws std::runtime_error naming `path` when it cannot be opened, std::invalid_argument
    // for a name that is no video (outputKind None), a size out of range or fps <= 0.
    VideoWriter(const std::string& path, int width, int height, double fps);
    ~VideoWriter();
    VideoWriter(const VideoWriter&) = delete;
    VideoWriter& operator=(const VideoWriter&) = delete;

    // One frame of width * height * 4 bytes, rows top to bottom.
    void addFrame(const std::uint8_t* rgba);
    // Completes the file and puts it at its name. Throws std::runtime_error on failure (the
    // target is then untouched).
    void finish();

    int frameCount() const { return frames_; }
    OutputKind kind() const { return kind_; }

    // The encoder behind a kind (video_writer.cpp picks one).
    struct Encoder {
        virtual ~Encoder() = default;
        virtual void add(const std::uint8_t* rgba) = 0;
        virtual void finish() = 0;   // everything in place at the target name
        virtual void discard() = 0;  // remove whatever was written
    };

private:
    OutputKind kind_;
    std::unique_ptr<Encoder> encoder_;
    int frames_ = 0;
    bool finished_ = false;
};

}  // namespace marionette::video
