// Videos read back through libavformat/libavcodec: the frame count and size are right for
// MP4, GIF and numbered PNGs; nothing is left behind by a failed or abandoned video; the
// GIF's palette is built from the frames' own colors.
#include <gtest/gtest.h>

#include <filesystem>
#include <unistd.h>

#include "video/palette.hpp"
#include "video/video_writer.hpp"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
}

using namespace marionette::video;
namespace fs = std::filesystem;

namespace {

struct VideoInfo {
    int frames = 0, width = 0, height = 0;
    std::string codec;
};

// Decodes every frame of the file's video stream.
VideoInfo readBack(const std::string& path) {
    VideoInfo info;
    AVFormatContext* format = nullptr;
    if (avformat_open_input(&format, path.c_str(), nullptr, nullptr) < 0) return info;
    avformat_find_stream_info(format, nullptr);
    const int s = av_find_best_stream(format, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
    if (s >= 0) {
        const AVCodecParameters* par = format->streams[s]->codecpar;
        info.width = par->width;
        info.height = par->height;
        info.codec = avcodec_get_name(par->codec_id);
        const AVCodec* decoder = avcodec_find_decoder(par->codec_id);
        AVCodecContext* ctx = avcodec_alloc_context3(decoder);
        avcodec_parameters_to_context(ctx, par);
        avcodec_open2(ctx, decoder, nullptr);
        AVPacket* packet = av_packet_alloc();
        AVFrame* frame = av_frame_alloc();
        const auto receive = [&] {
            while (avcodec_receive_frame(ctx, frame) == 0) ++info.frames;
        };
        while (av_read_frame(format, packet) >= 0) {
            if (packet->stream_index == s) {
                avcodec_send_packet(ctx, packet);
                receive();
            }
            av_packet_unref(packet);
        }
        avcodec_send_packet(ctx, nullptr);
        receive();
        av_frame_free(&frame);
        av_packet_free(&packet);
        avcodec_free_context(&ctx);
    }
    avformat_close_input(&format);
    return info;
}

// A square crossing a gradient: frame k of n.
std::vector<std::uint8_t> frame(int w, int h, int k) {
    std::vector<std::uint8_t> rgba(std::size_t(w) * h * 4);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            std::uint8_t* p = &rgba[(std::size_t(y) * w + x) * 4];
            const bool square = x >= 3 * k && x < 3 * k + 10 && y >= 10 && y < 20;
            p[0] = square ? 250 : std::uint8_t(x * 255 / w);
            p[1] = square ? 40 : std::uint8_t(y * 255 / h);
            p[2] = square ? 30 : 128;
            p[3] = 255;
        }
    return rgba;
}

class VideoWriterTest : public ::testing::Test {
protected:
    void SetUp() override {
        dir = fs::temp_directory_path() / ("video_test_" + std::to_string(::getpid()) + "_" +
                                           ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::create_directories(dir);
    }
    void TearDown() override { fs::remove_all(dir); }
    std::string at(const std::string& name) const { return (dir / name).string(); }
    int files() const { return static_cast<int>(std::distance(fs::directory_iterator(dir), {})); }
    void write(const std::string& path, int w, int h, int n, double fps = 10) {
        VideoWriter v(path, w, h, fps);
        for (int k = 0; k < n; ++k) v.addFrame(frame(w, h, k).data());
        EXPECT_EQ(v.frameCount(), n);
        v.finish();
    }
    fs::path dir;
};

}  // namespace

TEST(VideoOutput, KindsByName) {
    EXPECT_EQ(outputKind("a.mp4"), OutputKind::Mp4);
    EXPECT_EQ(outputKind("A.MP4"), OutputKind::Mp4);
    EXPECT_EQ(outputKind("a.gif"), OutputKind::Gif);
    EXPECT_EQ(outputKind("f%04d.png"), OutputKind::PngFrames);
    EXPECT_EQ(outputKind("out/f_%d.png"), OutputKind::PngFrames);
    EXPECT_EQ(outputKind("a.png"), OutputKind::None);
    EXPECT_EQ(outputKind("f%04d%d.png"), OutputKind::None);
    EXPECT_EQ(outputKind("f%s.png"), OutputKind::None);
    EXPECT_EQ(outputKind("a.jpg"), OutputKind::None);
    EXPECT_EQ(frameFileName("f%04d.png", 12), "f0012.png");
    EXPECT_EQ(frameFileName("100%%_%d.png", 7), "100%_7.png");
    EXPECT_EQ(frameFileName("f%02d.png", 123), "f123.png");
}

TEST_F(VideoWriterTest, Mp4HasEveryFrameAtItsSize) {
    write(at("a.mp4"), 64, 48, 17);
    const VideoInfo v = readBack(at("a.mp4"));
    EXPECT_EQ(v.codec, "h264");
    EXPECT_EQ(v.frames, 17);
    EXPECT_EQ(v.width, 64);
    EXPECT_EQ(v.height, 48);
    EXPECT_EQ(files(), 1);  // no temporary file beside it
}

TEST_F(VideoWriterTest, Mp4OfOddSizeLosesTheLastColumnAndRow) {
    write(at("odd.mp4"), 65, 49, 3);
    const VideoInfo v = readBack(at("odd.mp4"));
    EXPECT_EQ(v.frames, 3);
    EXPECT_EQ(v.width, 64);
    EXPECT_EQ(v.height, 48);
}

TEST_F(VideoWriterTest, GifHasEveryFrameAtItsSize) {
    write(at("a.gif"), 64, 48, 12);
    const VideoInfo v = readBack(at("a.gif"));
    EXPECT_EQ(v.codec, "gif");
    EXPECT_EQ(v.frames, 12);
    EXPECT_EQ(v.width, 64);
    EXPECT_EQ(v.height, 48);
    EXPECT_EQ(files(), 1);
}

TEST_F(VideoWriterTest, NumberedPngFrames) {
    write(at("f%04d.png"), 40, 30, 5);
    EXPECT_EQ(files(), 5);
    for (int k = 0; k < 5; ++k) {
        const std::string name = at("f000" + std::to_string(k) + ".png");
        ASSERT_TRUE(fs::exists(name)) << name;
        const VideoInfo v = readBack(name);
        EXPECT_EQ(v.frames, 1);
        EXPECT_EQ(v.width, 40);
        EXPECT_EQ(v.height, 30);
    }
}

TEST_F(VideoWriterTest, AnAbandonedVideoLeavesNothing) {
    for (const char* name : {"x.mp4", "x.gif", "x%03d.png"}) {
        {
            VideoWriter v(at(name), 32, 32, 10);
            v.addFrame(frame(32, 32, 0).data());
            v.addFrame(frame(32, 32, 1).data());
        }  // destroyed without finish(): an error on the way
        EXPECT_EQ(files(), 0) << name;
    }
}

TEST_F(VideoWriterTest, AnUnwritablePlaceIsAnErrorAndLeavesTheOldFile) {
    EXPECT_THROW(VideoWriter(at("no/such/dir/a.mp4"), 32, 32, 10), std::runtime_error);
    EXPECT_THROW(VideoWriter(at("no/such/dir/a.gif"), 32, 32, 10), std::runtime_error);
    write(at("keep.mp4"), 32, 32, 2);
    {
        VideoWriter v(at("keep.mp4"), 32, 32, 10);
        v.addFrame(frame(32, 32, 0).data());
    }
    EXPECT_EQ(readBack(at("keep.mp4")).frames, 2);  // the abandoned one did not replace it
    EXPECT_THROW(VideoWriter(at("a.png"), 32, 32, 10), std::invalid_argument);
    EXPECT_THROW(VideoWriter(at("a.mp4"), 32, 32, 0), std::invalid_argument);
}

TEST(GifPalette, MedianCutFindsTheImagesColors) {
    // Four flat colors: the palette has them (to 5 bits), and each maps to its own.
    const std::uint8_t colors[4][4] = {{250, 10, 10, 255}, {10, 250, 10, 255}, {10, 10, 250, 255}, {128, 128, 128, 255}};
    std::vector<std::uint8_t> rgba;
    for (int i = 0; i < 400; ++i) rgba.insert(rgba.end(), colors[i % 4], colors[i % 4] + 4);
    PaletteBuilder b;
    b.add(rgba.data(), 400);
    const Palette p = b.build(16);
    EXPECT_EQ(p.colors.size(), 4u);
    for (const auto& c : colors) {
        const auto& got = p.colors[p.indexOf[colorKey(c)]];
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(got[k], c[k], 1) << k;
    }
    // A smooth gradient of 1000 colors into 255: every color within a few levels of its entry.
    std::vector<std::uint8_t> ramp;
    for (int i = 0; i < 4096; ++i) {
        const std::uint8_t px[4] = {std::uint8_t(i % 256), std::uint8_t((i / 16) % 256), std::uint8_t(255 - i % 256), 255};
        ramp.insert(ramp.end(), px, px + 4);
    }
    PaletteBuilder r;
    r.add(ramp.data(), 4096);
    const Palette q = r.build(255);
    EXPECT_LE(q.colors.size(), 255u);
    double worst = 0;
    for (int i = 0; i < 4096; ++i) {
        const auto& e = q.colors[q.indexOf[colorKey(&ramp[i * 4])]];
        double d = 0;
        for (int k = 0; k < 3; ++k) d += (double(e[k]) - ramp[i * 4 + k]) * (double(e[k]) - ramp[i * 4 + k]);
        worst = std::max(worst, std::sqrt(d));
    }
    EXPECT_LT(worst, 40.0);
}
