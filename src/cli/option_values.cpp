#include "cli/option_values.hpp"

#include <charconv>
#include <cmath>
#include <stdexcept>

namespace marionette::cli {

namespace {

// All of [first, last) as one value of T, or nullopt (from_chars takes no sign '+', no
// spaces, no hex: exactly a decimal).
template <class T>
std::optional<T> wholeNumber(const char* first, const char* last) {
    if (first == last) return std::nullopt;
    T value{};
    const auto [end, error] = std::from_chars(first, last, value);
    if (error != std::errc() || end != last) return std::nullopt;
    return value;
}

}  // namespace

std::optional<ImageSize> parseImageSize(const std::string& text) {
    const auto x = text.find_first_of("xX");
    if (x == std::string::npos) return std::nullopt;
    const char* s = text.data();
    const auto w = wholeNumber<int>(s, s + x);
    const auto h = wholeNumber<int>(s + x + 1, s + text.size());
    if (!w || !h) return std::nullopt;
    return ImageSize{*w, *h};
}

std::optional<std::vector<float>> parseNumberList(const std::string& text) {
    std::vector<float> values;
    std::size_t start = 0;
    while (true) {
        const std::size_t comma = std::min(text.find(',', start), text.size());
        const auto v = wholeNumber<float>(text.data() + start, text.data() + comma);
        if (!v || !std::isfinite(*v)) return std::nullopt;
        values.push_back(*v);
        if (comma == text.size()) return values;
        start = comma + 1;
    }
}

CLI::Validator imageSizeValidator(ImageSize minimum, int maximum) {
    const std::string range = "with WIDTH " + std::to_string(minimum.width) + ".." + std::to_string(maximum) +
                              " and HEIGHT " + std::to_string(minimum.height) + ".." + std::to_string(maximum);
    return CLI::Validator(
        [minimum, maximum, range](std::string& text) -> std::string {
            const auto size = parseImageSize(text);
            if (!size) return "'" + text + "' is not WIDTHxHEIGHT (e.g. 800x600)";
            if (size->width < minimum.width || size->height < minimum.height || size->width > maximum ||
                size->height > maximum)
                return "'" + text + "' is out of range: give WIDTHxHEIGHT " + range;
            return {};
        },
        "WIDTHxHEIGHT", "image size");
}

CLI::Validator numberListValidator(int minCount, int maxCount, const std::string& form) {
    return CLI::Validator(
        [minCount, maxCount, form](std::string& text) -> std::string {
            const auto values = parseNumberList(text);
            const int count = values ? static_cast<int>(values->size()) : 0;
            if (!values || count < minCount || count > maxCount)
                return "'" + text + "' is not " + form + " (" +
                       (minCount == maxCount ? std::to_string(minCount) : std::to_string(minCount) + " or " + std::to_string(maxCount)) +
                       " numbers separated by commas, no spaces)";
            return {};
        },
        form, "number list");
}

ImageSize imageSizeOf(const std::string& validatedText) {
    const auto size = parseImageSize(validatedText);
    if (!size) throw std::logic_error("imageSizeOf: '" + validatedText + "' was not validated");
    return *size;
}

std::vector<float> numbersOf(const std::string& validatedText) {
    const auto values = parseNumberList(validatedText);
    if (!values) throw std::logic_error("numbersOf: '" + validatedText + "' was not validated");
    return *values;
}

}  // namespace marionette::cli
