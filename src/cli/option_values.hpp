// Option values with structure (an image size WxH, a list of numbers X,Y,Z), parsed strictly
// in one place and checked by CLI11 validators, so that `--size 12x` or `--camera 1,,2` is
// refused while the command line is read, as `--size: '12x' is not WIDTHxHEIGHT ...`,
// before anything is loaded. Commands call the parse functions only on validated text.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

namespace marionette::cli {

struct ImageSize {
    int width = 0, height = 0;
};

// "WxH" (or "WXH"), two decimal integers and nothing else; nullopt for anything else.
std::optional<ImageSize> parseImageSize(const std::string& text);
// Comma-separated finite decimals, none empty ("1,,2" and "1,2," are not lists); nullopt
// for anything else.
std::optional<std::vector<float>> parseNumberList(const std::string& text);

// WIDTHxHEIGHT with each side in [minimum, maximum].
CLI::Validator imageSizeValidator(ImageSize minimum, int maximum);
// Between minCount and maxCount numbers; `form` names them for the message: "YAW,PITCH[,DISTANCE]".
CLI::Validator numberListValidator(int minCount, int maxCount, const std::string& form);

// For values the validators let through.
ImageSize imageSizeOf(const std::string& validatedText);
std::vector<float> numbersOf(const std::string& validatedText);

}  // namespace marionette::cli
