#include "video/palette.hpp"

#include <algorithm>
#include <limits>

namespace marionette::video {

namespace {

constexpr int kKeys = 1 << 15;

int channel(int key, int c) { return (key >> (10 - 5 * c)) & 31; }

struct Box {
    std::vector<int> keys;  // the histogram's non-empty bins in the box
    std::uint64_t pixels = 0;
    int axis = 0, range = 0;  // its longest side, in bins
};

void measure(Box& b, const std::vector<std::uint32_t>& count) {
    int lo[3] = {31, 31, 31}, hi[3] = {0, 0, 0};
    b.pixels = 0;
    for (int k : b.keys) {
        b.pixels += count[k];
        for (int c = 0; c < 3; ++c) lo[c] = std::min(lo[c], channel(k, c)), hi[c] = std::max(hi[c], channel(k, c));
    }
    b.axis = 0;
    for (int c = 1; c < 3; ++c)
        if (hi[c] - lo[c] > hi[b.axis] - lo[b.axis]) b.axis = c;
    b.range = hi[b.axis] - lo[b.axis];
}

}  // namespace

PaletteBuilder::PaletteBuilder() : count_(kKeys, 0), sum_(kKeys, {0, 0, 0}) {}

void PaletteBuilder::add(const std::uint8_t* rgba, std::size_t pixels) {
    for (std::size_t i = 0; i < pixels; ++i, rgba += 4) {
        const int k = colorKey(rgba);
        ++count_[k];
        for (int c = 0; c < 3; ++c) sum_[k][c] += rgba[c];
    }
}

Palette PaletteBuilder::build(int size) const {
    std::vector<Box> boxes(1);
    for (int k = 0; k < kKeys; ++k)
        if (count_[k]) boxes[0].keys.push_back(k);
    measure(boxes[0], count_);
    // Split the box that costs most (pixels times its longest side squared) at its weighted
    // median, until there are enough boxes or none can be split.
    while (static_cast<int>(boxes.size()) < size) {
        int worst = -1;
        double cost = 0;
        for (std::size_t i = 0; i < boxes.size(); ++i) {
            const double c = double(boxes[i].pixels) * boxes[i].range * boxes[i].range;
            if (boxes[i].range > 0 && c > cost) cost = c, worst = static_cast<int>(i);
        }
        if (worst < 0) break;
        Box& b = boxes[worst];
        const int axis = b.axis;
        std::sort(b.keys.begin(), b.keys.end(), [&](int x, int y) { return channel(x, axis) < channel(y, axis); });
        std::uint64_t seen = 0;
        std::size_t cut = 1;
        for (; cut < b.keys.size(); ++cut) {
            seen += count_[b.keys[cut - 1]];
            if (seen * 2 >= b.pixels && channel(b.keys[cut], axis) != channel(b.keys[cut - 1], axis)) break;
        }
        while (cut < b.keys.size() && channel(b.keys[cut], axis) == channel(b.keys[cut - 1], axis)) ++cut;
        if (cut >= b.keys.size()) {  // all of the upper half shares one value: cut below it instead
            cut = 1;
            while (channel(b.keys[cut], axis) == channel(b.keys[0], axis)) ++cut;
        }
        Box upper;
        upper.keys.assign(b.keys.begin() + static_cast<std::ptrdiff_t>(cut), b.keys.end());
        b.keys.resize(cut);
        measure(b, count_);
        measure(upper, count_);
        boxes.push_back(std::move(upper));
    }

    Palette p;
    for (const Box& b : boxes) {
        if (b.keys.empty()) continue;
        std::uint64_t s[3] = {0, 0, 0};
        for (int k : b.keys)
            for (int c = 0; c < 3; ++c) s[c] += sum_[k][c];
        const std::uint64_t n = std::max<std::uint64_t>(b.pixels, 1);
        p.colors.push_back({std::uint8_t(s[0] / n), std::uint8_t(s[1] / n), std::uint8_t(s[2] / n)});
    }
    if (p.colors.empty()) p.colors.push_back({0, 0, 0});
    // Every 15-bit color to its nearest entry (the colors seen by their mean, others by their bin's middle).
    p.indexOf.assign(kKeys, 0);
    for (int k = 0; k < kKeys; ++k) {
        int rgb[3];
        for (int c = 0; c < 3; ++c)
            rgb[c] = count_[k] ? int(sum_[k][c] / count_[k]) : channel(k, c) * 8 + 4;
        int best = 0, bestDistance = std::numeric_limits<int>::max();
        for (std::size_t i = 0; i < p.colors.size(); ++i) {
            int d = 0;
            for (int c = 0; c < 3; ++c) d += (rgb[c] - p.colors[i][c]) * (rgb[c] - p.colors[i][c]);
            if (d < bestDistance) bestDistance = d, best = static_cast<int>(i);
        }
        p.indexOf[k] = static_cast<std::uint8_t>(best);
    }
    return p;
}

}  // namespace marionette::video
