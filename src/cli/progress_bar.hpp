// A progress bar on stderr for long commands:
//     render: [##############----------------]  47%  28/60 frames
// redrawn in place (\r) a few dozen times in all, then a last line with the time taken.
#pragma once

#include <chrono>
#include <string>

namespace marionette::cli {

class ProgressBar {
public:
    ProgressBar(std::string label, int total, std::string unit);
    // `done` of the total are finished.
    void update(int done);
    // Ends the bar's line: "render: 60 frames in 2.1 s (28.6 frames/s<detail>)<result>".
    void finish(const std::string& detail, const std::string& result);
    // Ends the bar's line without a result (on failure), so an error message starts afresh.
    ~ProgressBar();

private:
    std::string label_, unit_;
    int total_, shown_ = -1, width_ = 0;
    bool open_ = false;
    std::chrono::steady_clock::time_point start_;
};

}  // namespace marionette::cli
