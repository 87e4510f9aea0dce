#include "render/image.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <unistd.h>

#include "render/legend_image.hpp"

namespace marionette::render {
namespace {

namespace fs = std::filesystem;

std::string readAll(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

class ImageFiles : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("marionette_image_test_" + std::to_string(::getpid()));
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    fs::path dir_;
};

Image checker(int w, int h) {
    Image image(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            std::uint8_t* p = image.pixel(x, y);
            p[0] = std::uint8_t(((x + y) % 2) * 255), p[1] = std::uint8_t(x), p[2] = std::uint8_t(y), p[3] = 255;
        }
    return image;
}

TEST_F(ImageFiles, WritesPngAndJpegByExtension) {
    const Image image = checker(17, 9);
    writeImage((dir_ / "a.png").string(), image);
    writeImage((dir_ / "b.JPG").string(), image);
    writeImage((dir_ / "c.jpeg").string(), image);
    const std::string png = readAll(dir_ / "a.png");
    ASSERT_GT(png.size(), 24u);
    EXPECT_EQ(png.substr(1, 3), "PNG");
    // The IHDR chunk holds width and height, big-endian, at bytes 16..23.
    EXPECT_EQ(std::uint8_t(png[19]), 17);
    EXPECT_EQ(std::uint8_t(png[23]), 9);
    for (const char* jpeg : {"b.JPG", "c.jpeg"}) {
        const std::string bytes = readAll(dir_ / jpeg);
        ASSERT_GT(bytes.size(), 2u);
        EXPECT_EQ(std::uint8_t(bytes[0]), 0xFF);
        EXPECT_EQ(std::uint8_t(bytes[1]), 0xD8);  // the JPEG start-of-image marker
    }
    // Only the files asked for: no temporary files left beside them.
    EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 3);
}

TEST_F(ImageFiles, RefusesUnknownTypesAndUnwritablePlaces) {
    const Image image = checker(4, 4);
    EXPECT_FALSE(isSupportedImagePath("x.bmp"));
    EXPECT_TRUE(isSupportedImagePath("x.Png"));
    EXPECT_THROW(writeImage((dir_ / "x.bmp").string(), image), std::runtime_error);
    EXPECT_THROW(writeImage((dir_ / "missing" / "x.png").string(), image), std::runtime_error);
    EXPECT_THROW(writeImage((dir_ / "empty.png").string(), Image()), std::runtime_error);
    EXPECT_TRUE(fs::is_empty(dir_));
}

TEST(LegendImage, GoesBesideThePicture) {
    const Image image = checker(300, 200);
    Legend legend;
    legend.title = "dominant joint";
    legend.entries = {{"0 root", Vec3(1, 0, 0)}, {"1 tip", Vec3(0, 0, 1)}};
    const Image out = withLegend(image, legend, Vec3(0.1f, 0.1f, 0.1f));
    EXPECT_GT(out.width, image.width);
    EXPECT_EQ(out.height, image.height);
    // The picture itself is untouched.
    for (int y = 0; y < image.height; y += 7)
        for (int x = 0; x < image.width; x += 5)
            ASSERT_TRUE(std::equal(image.pixel(x, y), image.pixel(x, y) + 4, out.pixel(x, y)));
    // The panel has both swatches' colors.
    bool red = false, blue = false;
    for (int y = 0; y < out.height; ++y)
        for (int x = image.width; x < out.width; ++x) {
            const Vec3 c = out.color(x, y);
            red = red || (c.x() > 0.9f && c.z() < 0.1f);
            blue = blue || (c.z() > 0.9f && c.x() < 0.1f);
        }
    EXPECT_TRUE(red);
    EXPECT_TRUE(blue);
    EXPECT_EQ(withLegend(image, Legend{}, Vec3::Zero()).width, image.width);
}

}  // namespace
}  // namespace marionette::render
