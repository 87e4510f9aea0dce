#include "core/io/image_file.hpp"

#include <stb_image.h>
#include <stb_image_write.h>

#include <cstring>
#include <limits>

#include "core/error.hpp"
#include "core/io/text_scanner.hpp"

namespace marionette {

namespace {
constexpr int kMaxSide = 16384;
}

std::shared_ptr<const TextureImage> decodeImage(std::span<const std::uint8_t> bytes, const std::string& source) {
    if (bytes.empty()) throw InputError(source, 0, "the image is empty");
    if (bytes.size() > std::size_t(std::numeric_limits<int>::max())) throw InputError(source, 0, "the image is over 2 GB");
    const int size = static_cast<int>(bytes.size());
    int width = 0, height = 0, channels = 0;
    // Asked first, so that a huge image is refused before it is allocated.
    if (!stbi_info_from_memory(bytes.data(), size, &width, &height, &channels))
        throw InputError(source, 0, std::string("not an image stb_image can read (") + stbi_failure_reason() + ")");
    if (width <= 0 || height <= 0 || width > kMaxSide || height > kMaxSide)
        throw InputError(source, 0,
                         "image of " + std::to_string(width) + " x " + std::to_string(height) + " pixels (at most " +
                             std::to_string(kMaxSide) + " a side)");
    stbi_uc* pixels = stbi_load_from_memory(bytes.data(), size, &width, &height, &channels, 4);
    if (!pixels) throw InputError(source, 0, std::string("cannot decode the image (") + stbi_failure_reason() + ")");
    auto image = std::make_shared<TextureImage>();
    image->source = source;
    image->width = width;
    image->height = height;
    image->rgba.assign(pixels, pixels + std::size_t(width) * height * 4);
    stbi_image_free(pixels);
    return image;
}

std::shared_ptr<const TextureImage> readImageFile(const std::string& path) {
    const std::string bytes = readTextFile(path);
    return decodeImage({reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()}, path);
}

std::vector<std::uint8_t> encodePng(const TextureImage& image) {
    std::vector<std::uint8_t> out;
    stbi_write_png_to_func(
        [](void* context, void* data, int size) {
            auto* o = static_cast<std::vector<std::uint8_t>*>(context);
            const auto* b = static_cast<const std::uint8_t*>(data);
            o->insert(o->end(), b, b + size);
        },
        &out, image.width, image.height, 4, image.rgba.data(), image.width * 4);
    return out;
}

}  // namespace marionette
