// The three encoders behind VideoWriter, each in its own file.
#pragma once

#include <memory>
#include <string>

#include "video/video_writer.hpp"

namespace marionette::video {

std::unique_ptr<VideoWriter::Encoder> makeMp4Encoder(const std::string& path, int width, int height, double fps);
std::unique_ptr<VideoWriter::Encoder> makeGifEncoder(const std::string& path, int width, int height, double fps);
std::unique_ptr<VideoWriter::Encoder> makePngFramesEncoder(const std::string& pattern, int width, int height);

}  // namespace marionette::video
