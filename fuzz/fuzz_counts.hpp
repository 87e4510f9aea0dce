// The .attach and pose readers also take counts (joints, vertices) from the character they
// belong to. A fuzz input carries only text, so the counts are derived from it: the ones
// that make a well-formed file parse (the course files then get through whole), nudged by
// the input's size so that wrong counts are explored as well.
#pragma once

#include <algorithm>
#include <string_view>

#include "core/io/text_scanner.hpp"

namespace marionette::fuzz {

struct TextShape {
    int rows = 0;         // lines with at least one field (comments stripped)
    int firstFields = 0;  // fields on the first such line
};

inline TextShape shapeOf(std::string_view text) {
    TextScanner in(text, "");
    TextShape shape;
    while (in.nextLine()) {
        const int fields = static_cast<int>(in.fields().size());
        if (fields == 0) continue;
        if (shape.rows++ == 0) shape.firstFields = fields;
    }
    return shape;
}

// 0: the counts that fit; 1: one more; 2: one fewer; 3: the smallest (one joint, no vertex).
inline int nudgeOf(std::size_t size) { return static_cast<int>(size % 4); }

inline int nudged(int fitting, int nudge, int smallest) {
    switch (nudge) {
        case 1: return fitting + 1;
        case 2: return std::max(smallest, fitting - 1);
        case 3: return smallest;
        default: return fitting;
    }
}

}  // namespace marionette::fuzz
