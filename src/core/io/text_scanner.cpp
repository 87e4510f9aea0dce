#include "core/io/text_scanner.hpp"

#include "core/io/simple_decimal.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace marionette {

std::string readTextFile(const std::string& path) {
    // A directory opens like a file, and seeking to its end gives a nonsense size (the
    // allocation for it failed with std::bad_alloc): say what it is instead.
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) throw InputError(path, 0, "is a directory, not a file");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path, 0, "cannot open file");
    // Read straight into a string of the file's size: a growing stream buffer would hold up
    // to three times the file at its peak, which counts for a 10-million-vertex mesh.
    std::string text;
    in.seekg(0, std::ios::end);
    const std::streamoff size = in ? static_cast<std::streamoff>(in.tellg()) : -1;
    if (size > 0) {
        in.seekg(0, std::ios::beg);
        text.resize(static_cast<std::size_t>(size));
        in.read(text.data(), size);
        text.resize(static_cast<std::size_t>(in.gcount()));
    }
    // A pipe cannot seek, and a file may have grown: read whatever is left as a stream.
    in.clear();
    if (in.peek() != std::char_traits<char>::eof()) {
        std::ostringstream rest;
        rest << in.rdbuf();
        text += std::move(rest).str();
    }
    if (in.bad()) throw InputError(path, 0, "read error");
    return text;
}

namespace {

// Where the line that starts at pos ends (its '\n', or the text's end). Lines are short (20
// to 60 characters in the course files), where memchr's call and set-up cost more than the
// search itself (a tenth of loading Model1): 16 characters at a time with SSE2, inline.
std::size_t lineEnd(std::string_view text, std::size_t pos) {
    const char* const begin = text.data();
    const char* p = begin + pos;
    const char* const end = begin + text.size();
#if defined(__SSE2__)
    const __m128i newline = _mm_set1_epi8('\n');
    for (; end - p >= 16; p += 16) {
        const int hits = _mm_movemask_epi8(_mm_cmpeq_epi8(_mm_loadu_si128(reinterpret_cast<const __m128i*>(p)), newline));
        if (hits) return static_cast<std::size_t>(p - begin) + static_cast<std::size_t>(__builtin_ctz(static_cast<unsigned>(hits)));
    }
#endif
    for (; p != end; ++p)
        if (*p == '\n') break;
    return static_cast<std::size_t>(p - begin);
}

}  // namespace

bool TextScanner::nextLine() {
    if (pos_ >= text_.size()) return false;
    const std::size_t end = lineEnd(text_, pos_);
    const std::size_t start = pos_;
    std::string_view l = text_.substr(start, end - start);
    pos_ = end + 1;
    ++line_;
    if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
    if (!nextHashKnown_ || nextHash_ < start) {
        nextHash_ = std::min(text_.find('#', start), text_.size());
        nextHashKnown_ = true;
    }
    if (nextHash_ < start + l.size()) {
        const std::size_t hash = nextHash_ - start;
        comment_ = l.substr(hash);
        l = l.substr(0, hash);
    } else {
        comment_ = {};
    }
    current_ = l;
    split_ = false;
    return true;
}

const std::vector<std::string_view>& TextScanner::fields() {
    if (split_) return fields_;
    fields_.clear();
    std::size_t i = 0;
    const std::string_view l = current_;
    while (i < l.size()) {
        while (i < l.size() && isFieldSeparator(l[i])) ++i;
        const std::size_t start = i;
        while (i < l.size() && !isFieldSeparator(l[i])) ++i;
        if (i > start) fields_.push_back(l.substr(start, i - start));
    }
    split_ = true;
    return fields_;
}

bool TextScanner::blank() { return fields().empty(); }

std::string quoted(std::string_view field) {
    constexpr std::size_t kMax = 40;
    std::string s = "'";
    s += field.size() > kMax ? std::string(field.substr(0, kMax)) + "..." : std::string(field);
    return s + "'";
}

namespace {

// from_chars rejects a leading '+'; drop one, but only one, and not before a '-' ("+-1").
std::string_view withoutPlus(std::string_view f) {
    if (f.size() >= 2 && f[0] == '+' && f[1] != '-' && f[1] != '+') f.remove_prefix(1);
    return f;
}

// For a decimal that from_chars found out of range: whether it is too small (underflow,
// harmless: it reads as zero) rather than too large. The magnitude is 10^(p + e), p the
// place of the first nonzero digit (0 for 1.5, -3 for 0.001), e the exponent.
bool underflows(std::string_view digits) {
    if (!digits.empty() && digits[0] == '-') digits.remove_prefix(1);
    const std::size_t expAt = digits.find_first_of("eE");
    const std::string_view mantissa = digits.substr(0, expAt);
    const std::size_t point = std::min(mantissa.find('.'), mantissa.size());
    const std::size_t first = mantissa.find_first_not_of("0.");
    if (first == std::string_view::npos) return true;  // all zeros: zero, never large
    std::int64_t place = first < point ? static_cast<std::int64_t>(point - first - 1)
                                       : -static_cast<std::int64_t>(first - point);
    std::int64_t exponent = 0;
    if (expAt != std::string_view::npos) {
        std::string_view e = digits.substr(expAt + 1);
        const bool negative = !e.empty() && e[0] == '-';
        if (!e.empty() && (e[0] == '-' || e[0] == '+')) e.remove_prefix(1);
        for (char c : e) exponent = std::min<std::int64_t>(exponent * 10 + (c - '0'), 1'000'000'000'000);
        if (negative) exponent = -exponent;
    }
    return place + exponent < 0;
}

}  // namespace

bool parseSimpleDecimal(std::string_view f, double& out) {
    const char* end = f.data() + f.size();
    // A separator inside the field (never one from fields()) ends the scan early: not simple.
    return scanSimpleDecimal(f.data(), end, out) == end;
}

float TextScanner::parseFloat(std::string_view f, const char* what) const {
    if (double simple = 0.0; parseSimpleDecimal(f, simple)) return static_cast<float>(simple);
    const std::string_view digits = withoutPlus(f);
    double value = 0.0;
    const auto [ptr, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (ec == std::errc::result_out_of_range && ptr == digits.data() + digits.size()) {
        // Underflow (1e-400, or a 0. followed by 400 zeros) is harmless: zero. Overflow is an error.
        if (underflows(digits)) return 0.0f;
        fail(std::string(what) + " " + quoted(f) + " is out of range (larger than a float can hold)");
    }
    if (ec != std::errc() || ptr != digits.data() + digits.size() || digits.empty())
        fail(std::string(what) + " " + quoted(f) + " is not a number");
    if (!std::isfinite(value)) fail(std::string(what) + " " + quoted(f) + " is not finite");
    if (std::abs(value) > std::numeric_limits<float>::max())
        fail(std::string(what) + " " + quoted(f) + " is out of range (larger than a float can hold)");
    return static_cast<float>(value);
}

std::int64_t TextScanner::parseInt(std::string_view f, const char* what) const {
    const std::string_view digits = withoutPlus(f);
    std::int64_t value = 0;
    const auto [ptr, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (ec == std::errc::result_out_of_range) fail(std::string(what) + " " + quoted(f) + " is out of range");
    if (ec != std::errc() || ptr != digits.data() + digits.size() || digits.empty())
        fail(std::string(what) + " " + quoted(f) + " is not an integer");
    return value;
}

}  // namespace marionette
