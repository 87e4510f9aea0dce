// MP4 (H.264 through libx264), frames converted from RGBA to yuv420p by libswscale.
#include <stdexcept>

#include "video/encoders.hpp"
#include "video/muxer.hpp"

extern "C" {
#include <libswscale/swscale.h>
}

namespace marionette::video {

namespace {

class Mp4Encoder : public VideoWriter::Encoder {
public:
    Mp4Encoder(const std::string& path, int width, int height, double fps)
        : width_(width), height_(height), muxer_(open(path, width & ~1, height & ~1, fps)) {
        // yuv420p halves the chroma both ways: an odd last column or row is left out.
        scaler_ = sws_getContext(width & ~1, height & ~1, AV_PIX_FMT_RGBA, width & ~1, height & ~1, AV_PIX_FMT_YUV420P,
                                 SWS_BILINEAR, nullptr, nullptr, nullptr);
        if (!scaler_) throw std::runtime_error(path + ": no RGBA to yuv420p conversion");
    }
    ~Mp4Encoder() override { sws_freeContext(scaler_); }

    void add(const std::uint8_t* rgba) override {
        AVFrame* f = muxer_.frame();
        const std::uint8_t* planes[1] = {rgba};
        const int strides[1] = {width_ * 4};
        sws_scale(scaler_, planes, strides, 0, height_ & ~1, f->data, f->linesize);
        muxer_.send();
    }
    void finish() override { muxer_.finish(); }
    void discard() override { muxer_.discard(); }

private:
    static Muxer open(const std::string& path, int width, int height, double fps) {
        AVDictionary* codec = nullptr;
        av_dict_set(&codec, "preset", "medium", 0);
        av_dict_set(&codec, "crf", "20", 0);
        AVDictionary* format = nullptr;
        av_dict_set(&format, "movflags", "+faststart", 0);  // playable while it downloads
        struct Free {
            AVDictionary** a;
            AVDictionary** b;
            ~Free() { av_dict_free(a), av_dict_free(b); }
        } free{&codec, &format};
        return Muxer(path, "mp4", "libx264", width, height, fps, AV_PIX_FMT_YUV420P, &codec, &format);
    }

    int width_, height_;
    Muxer muxer_;
    SwsContext* scaler_ = nullptr;
};

}  // namespace

std::unique_ptr<VideoWriter::Encoder> makeMp4Encoder(const std::string& path, int width, int height, double fps) {
    return std::make_unique<Mp4Encoder>(path, width, height, fps);
}

}  // namespace marionette::video
