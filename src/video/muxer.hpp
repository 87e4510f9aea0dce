// What the MP4 and GIF encoders share: one video stream encoded by libavcodec and muxed by
// libavformat into a temporary file beside the target, renamed over it only at the end.
#pragma once

#include <string>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
}

namespace marionette::video {

// av_strerror's words for an FFmpeg error code.
std::string ffmpegError(int code);

// A file beside `target` (target.tmp.XXXXXX) that becomes `target` on commit() and is
// removed otherwise.
class TemporaryFile {
public:
    explicit TemporaryFile(const std::string& target);
    ~TemporaryFile();
    const std::string& path() const { return path_; }
    // Flushes it to disk and renames it to the target; throws std::runtime_error on failure.
    void commit();
    void remove();

private:
    std::string target_, path_;
    bool done_ = false;
};

class Muxer {
public:
    // `format`: libavformat's muxer name ("mp4", "gif"); `encoder`: libavcodec's ("libx264", "gif").
    // `configure` sets the codec context's own fields before it is opened.
    Muxer(const std::string& target, const char* format, const char* encoder, int width, int height, double fps,
          AVPixelFormat pixels, AVDictionary** codecOptions, AVDictionary** formatOptions);
    ~Muxer();
    Muxer(const Muxer&) = delete;
    Muxer& operator=(const Muxer&) = delete;

    // The next frame to fill, of the codec's pixel format and size (its pts is set by send()).
    // The encoder may still hold the last one: this gives a writable buffer.
    AVFrame* frame();
    void send();      // encodes frame() as the next frame
    void finish();    // flushes, writes the trailer, renames into place
    void discard();

private:
    void drain(bool flushing);

    std::string target_;
    TemporaryFile file_;
    AVFormatContext* format_ = nullptr;
    AVCodecContext* codec_ = nullptr;
    AVStream* stream_ = nullptr;
    AVFrame* frame_ = nullptr;
    AVPacket* packet_ = nullptr;
    std::int64_t next_ = 0;
    bool open_ = false;
};

}  // namespace marionette::video
