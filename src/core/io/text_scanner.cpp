#include "core/io/text_scanner.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

namespace marionette {

std::string readTextFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path, 0, "cannot open file");
    std::ostringstream ss;
    ss << in.rdbuf();
    if (in.bad()) throw InputError(path, 0, "read error");
    return std::move(ss).str();
}

bool TextScanner::nextLine() {
    if (pos_ >= text_.size()) return false;
    std::size_t end = text_.find('\n', pos_);
    if (end == std::string_view::npos) end = text_.size();
    std::string_view l = text_.substr(pos_, end - pos_);
    pos_ = end + 1;
    ++line_;
    if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
    const std::size_t hash = l.find('#');
    if (hash != std::string_view::npos) {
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
        while (i < l.size() && (l[i] == ' ' || l[i] == '\t' || l[i] == '\f' || l[i] == '\v' || l[i] == '\r')) ++i;
        const std::size_t start = i;
        while (i < l.size() && !(l[i] == ' ' || l[i] == '\t' || l[i] == '\f' || l[i] == '\v' || l[i] == '\r')) ++i;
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

float TextScanner::parseFloat(std::string_view f, const char* what) const {
    std::string_view digits = f;
    if (!digits.empty() && digits[0] == '+') digits.remove_prefix(1);  // from_chars rejects a leading '+'
    double value = 0.0;
    const auto [ptr, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (ec == std::errc::result_out_of_range) {
        // Underflow (1e-400) is harmless: treat as zero. Overflow is an error.
        const bool tiny = digits.find_first_of("eE") != std::string_view::npos &&
                          digits.find('-', digits.find_first_of("eE")) != std::string_view::npos;
        if (tiny) return 0.0f;
        fail(std::string(what) + " " + quoted(f) + " is out of range");
    }
    if (ec != std::errc() || ptr != digits.data() + digits.size() || digits.empty())
        fail(std::string(what) + " " + quoted(f) + " is not a number");
    if (!std::isfinite(value)) fail(std::string(what) + " " + quoted(f) + " is not finite");
    if (std::abs(value) > std::numeric_limits<float>::max())
        fail(std::string(what) + " " + quoted(f) + " is out of range (larger than a float can hold)");
    return static_cast<float>(value);
}

std::int64_t TextScanner::parseInt(std::string_view f, const char* what) const {
    std::string_view digits = f;
    if (!digits.empty() && digits[0] == '+') digits.remove_prefix(1);
    std::int64_t value = 0;
    const auto [ptr, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (ec == std::errc::result_out_of_range) fail(std::string(what) + " " + quoted(f) + " is out of range");
    if (ec != std::errc() || ptr != digits.data() + digits.size() || digits.empty())
        fail(std::string(what) + " " + quoted(f) + " is not an integer");
    return value;
}

}  // namespace marionette
