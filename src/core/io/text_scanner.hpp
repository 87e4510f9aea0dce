// Line-by-line scanning of text files, shared by every text reader.
//
// Lines end in \n, \r\n or the end of the text (no final newline is fine). Fields are
// separated by spaces or tabs. Numbers are parsed with std::from_chars (no locale, no
// allocation) and must be finite and fit a float: NaN, Inf and 1e39 are errors that name
// the file and line.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.hpp"

namespace marionette {

// Reads a whole file; throws InputError(path, 0, ...) when it cannot be read.
std::string readTextFile(const std::string& path);

class TextScanner {
public:
    TextScanner(std::string_view text, std::string source) : text_(text), source_(std::move(source)) {}

    // Advances to the next line; false at the end of the text. The line excludes its end
    // of line and anything from a '#' on when comments are stripped.
    bool nextLine();
    int lineNumber() const { return line_; }
    std::string_view line() const { return current_; }
    // The part of the current line from the first '#' on (empty when there is none).
    std::string_view comment() const { return comment_; }
    // Splits the current line (without its comment) into fields; reuses the vector.
    const std::vector<std::string_view>& fields();
    bool blank();

    [[noreturn]] void fail(const std::string& what) const { throw InputError(source_, line_, what); }
    const std::string& source() const { return source_; }

    float parseFloat(std::string_view field, const char* what) const;
    std::int64_t parseInt(std::string_view field, const char* what) const;

private:
    std::string_view text_;
    std::string source_;
    std::size_t pos_ = 0;
    int line_ = 0;
    std::string_view current_, comment_;
    std::vector<std::string_view> fields_;
    bool split_ = false;
    // The next '#' at or after the current line's start (text_.size() when there is none),
    // found once for many lines: most files have no comments, and one search of the whole
    // text is far cheaper than one per line.
    std::size_t nextHash_ = 0;
    bool nextHashKnown_ = false;
};

// parseFloat's fast path, for readers with their own loops: [-]digits[.digits] with at
// most 15 digits gives the same double as std::from_chars; false for anything else.
bool parseSimpleDecimal(std::string_view field, double& out);
// The field separators: ' ', '\t', '\v', '\f', '\r'.
inline bool isFieldSeparator(char c) {
    return c == ' ' || static_cast<unsigned char>(c - '\t') <= static_cast<unsigned char>('\r' - '\t');
}
// The same fast path, scanning a line in place: scanSimpleDecimal in io/simple_decimal.hpp.

// For messages: the field, cut short when it is huge.
std::string quoted(std::string_view field);

}  // namespace marionette
