// An optimized palette for a GIF: median cut over the histogram of every frame's colors (at 5
// bits a channel), each box's color the mean of the pixels in it; then every color to its
// nearest palette entry by a table lookup.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace marionette::video {

// A color reduced to 15 bits: 5 of red, green, blue.
inline std::uint16_t colorKey(const std::uint8_t* rgba) {
    return static_cast<std::uint16_t>((rgba[0] >> 3) << 10 | (rgba[1] >> 3) << 5 | (rgba[2] >> 3));
}

struct Palette {
    std::vector<std::array<std::uint8_t, 3>> colors;  // at most the size asked for
    std::vector<std::uint8_t> indexOf;                // colorKey -> palette index, 32768 entries
};

class PaletteBuilder {
public:
    PaletteBuilder();
    void add(const std::uint8_t* rgba, std::size_t pixels);
    // At most `size` (1..256) colors.
    Palette build(int size) const;

private:
    std::vector<std::uint32_t> count_;
    std::vector<std::array<std::uint64_t, 3>> sum_;
};

}  // namespace marionette::video
