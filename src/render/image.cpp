#include "render/image.hpp"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <epoxy/gl.h>
#include <stb_image_write.h>
#include <stdexcept>

#include "core/io/atomic_file.hpp"

namespace marionette::render {

namespace {
enum class ImageFormat { Png, Jpeg, Unknown };

ImageFormat formatOf(const std::string& path) {
    const auto dot = path.find_last_of('.');
    if (dot == std::string::npos) return ImageFormat::Unknown;
    std::string ext = path.substr(dot + 1);
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char ch) { return std::tolower(ch); });
    if (ext == "png") return ImageFormat::Png;
    if (ext == "jpg" || ext == "jpeg") return ImageFormat::Jpeg;
    return ImageFormat::Unknown;
}

void writeToFile(void* context, void* data, int size) {
    std::fwrite(data, 1, std::size_t(size), static_cast<std::FILE*>(context));
}
}  // namespace

Vec3 Image::color(int x, int y) const {
    const std::uint8_t* p = pixel(x, y);
    return Vec3(p[0], p[1], p[2]) / 255.0f;
}

Image readPixels(int x, int y, int width, int height) {
    Image image(width, height);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(x, y, width, height, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
    // GL's rows run bottom to top; images (and files) run top to bottom.
    const std::size_t rowBytes = std::size_t(width) * 4;
    std::vector<std::uint8_t> row(rowBytes);
    for (int top = 0, bottom = height - 1; top < bottom; ++top, --bottom) {
        std::memcpy(row.data(), image.pixel(0, top), rowBytes);
        std::memcpy(image.pixel(0, top), image.pixel(0, bottom), rowBytes);
        std::memcpy(image.pixel(0, bottom), row.data(), rowBytes);
    }
    return image;
}

bool isSupportedImagePath(const std::string& path) { return formatOf(path) != ImageFormat::Unknown; }

void writeImage(const std::string& path, const Image& image, int jpegQuality) {
    const ImageFormat format = formatOf(path);
    if (format == ImageFormat::Unknown)
        throw std::runtime_error(path + ": unknown image type (use .png, .jpg or .jpeg)");
    if (image.width <= 0 || image.height <= 0) throw std::runtime_error(path + ": empty image");
    writeFileAtomically(path, [&](std::FILE* out) {
        const int ok = format == ImageFormat::Png
                           ? stbi_write_png_to_func(writeToFile, out, image.width, image.height, 4,
                                                    image.rgba.data(), image.width * 4)
                           : stbi_write_jpg_to_func(writeToFile, out, image.width, image.height, 4,
                                                    image.rgba.data(), jpegQuality);
        if (!ok) throw std::runtime_error(path + ": could not encode the image");
    });
}

}  // namespace marionette::render
