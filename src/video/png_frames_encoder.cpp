// Numbered PNG frames (OUT%04d.png), each encoded by libavcodec's PNG encoder and written
// atomically; if the sequence is abandoned, the frames already written are removed.
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "core/io/atomic_file.hpp"
#include "video/encoders.hpp"
#include "video/muxer.hpp"

namespace marionette::video {

namespace {

class PngFramesEncoder : public VideoWriter::Encoder {
public:
    PngFramesEncoder(const std::string& pattern, int width, int height) : pattern_(pattern), width_(width), height_(height) {
        const AVCodec* png = avcodec_find_encoder(AV_CODEC_ID_PNG);
        codec_ = png ? avcodec_alloc_context3(png) : nullptr;
        frame_ = av_frame_alloc();
        packet_ = av_packet_alloc();
        if (!codec_ || !frame_ || !packet_) throw std::runtime_error(pattern + ": no PNG encoder");
        codec_->width = width;
        codec_->height = height;
        codec_->pix_fmt = AV_PIX_FMT_RGBA;
        codec_->time_base = {1, 25};
        int err = avcodec_open2(codec_, png, nullptr);
        if (err < 0) throw std::runtime_error(pattern + ": cannot open the PNG encoder: " + ffmpegError(err));
        frame_->format = AV_PIX_FMT_RGBA;
        frame_->width = width;
        frame_->height = height;
        if ((err = av_frame_get_buffer(frame_, 0)) < 0) throw std::runtime_error(pattern + ": frame buffer: " + ffmpegError(err));
    }
    ~PngFramesEncoder() override {
        avcodec_free_context(&codec_);
        av_frame_free(&frame_);
        av_packet_free(&packet_);
    }

    void add(const std::uint8_t* rgba) override {
        int err = av_frame_make_writable(frame_);
        for (int y = 0; err >= 0 && y < height_; ++y)
            std::memcpy(frame_->data[0] + std::ptrdiff_t(y) * frame_->linesize[0], rgba + std::size_t(y) * width_ * 4, std::size_t(width_) * 4);
        const std::string name = frameFileName(pattern_, static_cast<int>(written_.size()));
        if (err >= 0) err = avcodec_send_frame(codec_, frame_);
        if (err >= 0) err = avcodec_receive_packet(codec_, packet_);
        if (err < 0) throw std::runtime_error(name + ": PNG encoding failed: " + ffmpegError(err));
        written_.push_back(name);  // before the write: a failed one leaves nothing, but is removed too
        writeFileAtomically(name, [&](std::FILE* out) { std::fwrite(packet_->data, 1, std::size_t(packet_->size), out); });
        av_packet_unref(packet_);
    }
    void finish() override { written_.clear(); }
    void discard() override {
        for (const std::string& name : written_) std::remove(name.c_str());
        written_.clear();
    }

private:
    std::string pattern_;
    int width_, height_;
    AVCodecContext* codec_ = nullptr;
    AVFrame* frame_ = nullptr;
    AVPacket* packet_ = nullptr;
    std::vector<std::string> written_;
};

}  // namespace

std::unique_ptr<VideoWriter::Encoder> makePngFramesEncoder(const std::string& pattern, int width, int height) {
    return std::make_unique<PngFramesEncoder>(pattern, width, height);
}

}  // namespace marionette::video
