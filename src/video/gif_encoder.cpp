// GIF through libavcodec's encoder: one palette for the whole animation (palette.hpp), so
// every frame's colors are held (15 bits a pixel) until finish() has seen them all. The
// encoder keeps only the rectangle that changed from frame to frame; the muxer loops forever.
#include <cstring>
#include <vector>

#include "video/encoders.hpp"
#include "video/muxer.hpp"
#include "video/palette.hpp"

namespace marionette::video {

namespace {

class GifEncoder : public VideoWriter::Encoder {
public:
    GifEncoder(const std::string& path, int width, int height, double fps)
        : path_(path), width_(width), height_(height), fps_(fps), file_(path) {}

    void add(const std::uint8_t* rgba) override {
        const std::size_t n = std::size_t(width_) * height_;
        palette_.add(rgba, n);
        const std::size_t at = keys_.size();
        keys_.resize(at + n);
        for (std::size_t i = 0; i < n; ++i) keys_[at + i] = colorKey(rgba + 4 * i);
    }

    void finish() override {
        // One entry stays free: the encoder marks unchanged pixels with an unused index.
        const Palette palette = palette_.build(255);
        file_.remove();  // the muxer makes its own temporary file
        AVDictionary* format = nullptr;
        av_dict_set(&format, "loop", "0", 0);
        Muxer muxer(path_, "gif", "gif", width_, height_, fps_, AV_PIX_FMT_PAL8, nullptr, &format);
        av_dict_free(&format);
        const std::size_t n = std::size_t(width_) * height_;
        for (std::size_t start = 0; start < keys_.size(); start += n) {
            AVFrame* f = muxer.frame();
            for (int y = 0; y < height_; ++y) {
                std::uint8_t* row = f->data[0] + std::ptrdiff_t(y) * f->linesize[0];
                const std::uint16_t* in = keys_.data() + start + std::size_t(y) * width_;
                for (int x = 0; x < width_; ++x) row[x] = palette.indexOf[in[x]];
            }
            auto* argb = reinterpret_cast<std::uint32_t*>(f->data[1]);
            for (int i = 0; i < 256; ++i) {
                const auto& c = palette.colors[std::min<std::size_t>(i, palette.colors.size() - 1)];
                argb[i] = 0xFF000000u | std::uint32_t(c[0]) << 16 | std::uint32_t(c[1]) << 8 | c[2];
            }
            muxer.send();
        }
        muxer.finish();
    }

    void discard() override { file_.remove(); }

private:
    std::string path_;
    int width_, height_;
    double fps_;
    TemporaryFile file_;  // holds the name's place (and says early when the folder is not writable)
    PaletteBuilder palette_;
    std::vector<std::uint16_t> keys_;
};

}  // namespace

std::unique_ptr<VideoWriter::Encoder> makeGifEncoder(const std::string& path, int width, int height, double fps) {
    return std::make_unique<GifEncoder>(path, width, height, fps);
}

}  // namespace marionette::video
