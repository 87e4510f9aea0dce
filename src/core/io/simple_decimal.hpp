// parseSimpleDecimal's fast path (text_scanner.hpp) on the field that starts at p and ends
// at the next separator or at end, inline for the readers' hot loops (.obj vertices, .attach
// rows): a call per number cost about a twentieth of loading Model1. Only the readers' .cpp
// files include it, so that changing it rebuilds three files.
#pragma once

#include <cstdint>

#include "core/io/text_scanner.hpp"

namespace marionette {

// The common case, [-]digits[.digits] with at most 15 digits, without from_chars: the
// digits make an integer m < 2^53 and m / 10^k (k <= 15) is one correctly rounded division
// of two exact doubles, so the result is the same double from_chars would give (Clinger's
// fast path). Null for anything else, which takes the general path. It scans and converts
// in the same loop, so that a reader's own loop does not first look for the field's end.
inline const char* scanSimpleDecimal(const char* p, const char* end, double& out) {
    static constexpr double kPow10[] = {1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15};
    const bool negative = p != end && *p == '-';
    if (negative) ++p;
    std::uint64_t mantissa = 0;
    int digits = 0, fraction = -1;  // fraction: digits after the point, -1 before it
    for (; p != end && !isFieldSeparator(*p); ++p) {
        const char c = *p;
        if (c >= '0' && c <= '9') {
            mantissa = mantissa * 10 + static_cast<std::uint64_t>(c - '0');
            if (++digits > 15) return nullptr;
            if (fraction >= 0) ++fraction;
        } else if (c == '.' && fraction < 0) {
            fraction = 0;
        } else {
            return nullptr;
        }
    }
    if (digits == 0) return nullptr;
    const double value = static_cast<double>(mantissa) / kPow10[fraction > 0 ? fraction : 0];
    out = negative ? -value : value;
    return p;
}

}  // namespace marionette
