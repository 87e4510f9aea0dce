#include "video/muxer.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <stdexcept>
#include <sys/stat.h>
#include <unistd.h>

extern "C" {
#include <libavutil/opt.h>
}

namespace marionette::video {

std::string ffmpegError(int code) {
    char text[AV_ERROR_MAX_STRING_SIZE] = {};
    av_strerror(code, text, sizeof text);
    return text;
}

TemporaryFile::TemporaryFile(const std::string& target) : target_(target) {
    std::string name = target + ".tmp.XXXXXX";
    const int fd = ::mkstemp(name.data());
    if (fd < 0) throw std::runtime_error(target + ": cannot create file: " + std::strerror(errno));
    ::close(fd);
    path_ = name;
}

TemporaryFile::~TemporaryFile() { remove(); }

void TemporaryFile::remove() {
    if (!done_) ::unlink(path_.c_str());
    done_ = true;
}

void TemporaryFile::commit() {
    const int fd = ::open(path_.c_str(), O_RDONLY);
    const bool synced = fd >= 0 && ::fsync(fd) == 0;
    if (fd >= 0) ::close(fd);
    if (!synced) throw std::runtime_error(target_ + ": write failed: " + std::strerror(errno));
    // mkstemp makes it 0600; a finished video gets the usual permissions (0666 less the umask).
    const mode_t mask = ::umask(0);
    ::umask(mask);
    ::chmod(path_.c_str(), 0666 & ~mask);
    if (std::rename(path_.c_str(), target_.c_str()) != 0)
        throw std::runtime_error(target_ + ": cannot write file: " + std::strerror(errno));
    done_ = true;
}

Muxer::Muxer(const std::string& target, const char* format, const char* encoder, int width, int height, double fps,
             AVPixelFormat pixels, AVDictionary** codecOptions, AVDictionary** formatOptions)
    : target_(target), file_(target) {
    const auto fail = [&](const std::string& what, int code) {
        throw std::runtime_error(target + ": " + what + (code ? ": " + ffmpegError(code) : std::string()));
    };
    const AVCodec* codec = avcodec_find_encoder_by_name(encoder);
    if (!codec) fail(std::string("this FFmpeg has no ") + encoder + " encoder", 0);
    int err = avformat_alloc_output_context2(&format_, nullptr, format, file_.path().c_str());
    if (err < 0 || !format_) fail(std::string("no ") + format + " muxer", err);
    stream_ = avformat_new_stream(format_, nullptr);
    codec_ = avcodec_alloc_context3(codec);
    frame_ = av_frame_alloc();
    packet_ = av_packet_alloc();
    if (!stream_ || !codec_ || !frame_ || !packet_) fail("out of memory", 0);

    // Time in frames: fps as a rational (29.97 -> 30000/1001).
    const AVRational rate = av_d2q(fps, 100000);
    codec_->width = width;
    codec_->height = height;
    codec_->pix_fmt = pixels;
    codec_->time_base = av_inv_q(rate);
    codec_->framerate = rate;
    stream_->time_base = codec_->time_base;
    stream_->avg_frame_rate = rate;
    if (format_->oformat->flags & AVFMT_GLOBALHEADER) codec_->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
    if ((err = avcodec_open2(codec_, codec, codecOptions)) < 0) fail(std::string("cannot open the ") + encoder + " encoder", err);
    if ((err = avcodec_parameters_from_context(stream_->codecpar, codec_)) < 0) fail("codec parameters", err);

    frame_->format = pixels;
    frame_->width = width;
    frame_->height = height;
    if ((err = av_frame_get_buffer(frame_, 0)) < 0) fail("frame buffer", err);
    if ((err = avio_open(&format_->pb, file_.path().c_str(), AVIO_FLAG_WRITE)) < 0) fail("cannot create file", err);
    open_ = true;
    if ((err = avformat_write_header(format_, formatOptions)) < 0) fail("cannot write the header", err);
}

Muxer::~Muxer() {
    if (format_ && open_) avio_closep(&format_->pb);
    avformat_free_context(format_);
    avcodec_free_context(&codec_);
    av_frame_free(&frame_);
    av_packet_free(&packet_);
}

void Muxer::drain(bool flushing) {
    for (;;) {
        const int err = avcodec_receive_packet(codec_, packet_);
        if (err == AVERROR(EAGAIN) || (flushing && err == AVERROR_EOF)) return;
        if (err < 0) throw std::runtime_error(target_ + ": encoding failed: " + ffmpegError(err));
        av_packet_rescale_ts(packet_, codec_->time_base, stream_->time_base);
        packet_->stream_index = stream_->index;
        const int w = av_interleaved_write_frame(format_, packet_);
        if (w < 0) throw std::runtime_error(target_ + ": write failed: " + ffmpegError(w));
    }
}

AVFrame* Muxer::frame() {
    const int err = av_frame_make_writable(frame_);
    if (err < 0) throw std::runtime_error(target_ + ": frame buffer: " + ffmpegError(err));
    return frame_;
}

void Muxer::send() {
    frame_->pts = next_++;
    const int err = avcodec_send_frame(codec_, frame_);
    if (err < 0) throw std::runtime_error(target_ + ": encoding failed: " + ffmpegError(err));
    drain(false);
}

void Muxer::finish() {
    const int err = avcodec_send_frame(codec_, nullptr);
    if (err < 0) throw std::runtime_error(target_ + ": encoding failed: " + ffmpegError(err));
    drain(true);
    const int t = av_write_trailer(format_);
    if (t < 0) throw std::runtime_error(target_ + ": write failed: " + ffmpegError(t));
    const int c = avio_closep(&format_->pb);
    open_ = false;
    if (c < 0) throw std::runtime_error(target_ + ": write failed: " + ffmpegError(c));
    file_.commit();
}

void Muxer::discard() {
    if (open_) avio_closep(&format_->pb);
    open_ = false;
    file_.remove();
}

}  // namespace marionette::video
