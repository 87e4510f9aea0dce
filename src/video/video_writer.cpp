#include "video/video_writer.hpp"

#include <algorithm>
#include <cctype>
#include <regex>
#include <stdexcept>

#include "video/encoders.hpp"

extern "C" {
#include <libavutil/log.h>
}

namespace marionette::video {

namespace {

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return s;
}

bool endsWith(const std::string& s, const std::string& suffix) {
    return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// One %d or %0Nd, and no other '%' but "%%".
const std::regex kFramePattern(R"(^(?:[^%]|%%)*%(0[1-9])?d(?:[^%]|%%)*$)");

}  // namespace

OutputKind outputKind(const std::string& path) {
    const std::string l = lower(path);
    if (endsWith(l, ".png") && std::regex_match(path, kFramePattern)) return OutputKind::PngFrames;
    if (l.find('%') != std::string::npos) return OutputKind::None;
    if (endsWith(l, ".mp4")) return OutputKind::Mp4;
    if (endsWith(l, ".gif")) return OutputKind::Gif;
    return OutputKind::None;
}

std::string frameFileName(const std::string& pattern, int frame) {
    std::string out;
    for (std::size_t i = 0; i < pattern.size(); ++i) {
        if (pattern[i] != '%') {
            out += pattern[i];
            continue;
        }
        if (i + 1 < pattern.size() && pattern[i + 1] == '%') {
            out += '%';
            ++i;
            continue;
        }
        std::size_t j = i + 1;
        int width = 0;
        if (j < pattern.size() && pattern[j] == '0') {
            ++j;
            while (j < pattern.size() && std::isdigit(static_cast<unsigned char>(pattern[j]))) width = width * 10 + (pattern[j++] - '0');
        }
        std::string number = std::to_string(frame);
        if (static_cast<int>(number.size()) < width) number.insert(0, static_cast<std::size_t>(width) - number.size(), '0');
        out += number;
        i = j;  // at the 'd'
    }
    return out;
}

VideoWriter::VideoWriter(const std::string& path, int width, int height, double fps) : kind_(outputKind(path)) {
    av_log_set_level(AV_LOG_ERROR);  // the encoders' chatter (x264's settings) is not the user's business
    if (kind_ == OutputKind::None)
        throw std::invalid_argument(path + ": not a video name (.mp4, .gif, or a .png name with %04d for numbered frames)");
    if (width < 2 || height < 2 || width > 16384 || height > 16384)
        throw std::invalid_argument(path + ": a video frame is 2x2 to 16384x16384 pixels");
    if (!(fps > 0) || fps > 1000) throw std::invalid_argument(path + ": fps must be in (0, 1000]");
    switch (kind_) {
    case OutputKind::Mp4: encoder_ = makeMp4Encoder(path, width, height, fps); break;
    case OutputKind::Gif: encoder_ = makeGifEncoder(path, width, height, fps); break;
    case OutputKind::PngFrames: encoder_ = makePngFramesEncoder(path, width, height); break;
    case OutputKind::None: break;
    }
}

VideoWriter::~VideoWriter() {
    if (!finished_ && encoder_) encoder_->discard();
}

void VideoWriter::addFrame(const std::uint8_t* rgba) {
    encoder_->add(rgba);
    ++frames_;
}

void VideoWriter::finish() {
    if (frames_ == 0) throw std::runtime_error("no frames to write");
    encoder_->finish();
    finished_ = true;
}

}  // namespace marionette::video
