#include "cli/progress_bar.hpp"

#include <algorithm>
#include <cstdio>

namespace marionette::cli {

ProgressBar::ProgressBar(std::string label, int total, std::string unit)
    : label_(std::move(label)), unit_(std::move(unit)), total_(std::max(total, 1)), start_(std::chrono::steady_clock::now()) {
    update(0);
}

void ProgressBar::update(int done) {
    constexpr int kWidth = 30;
    const int percent = static_cast<int>(100LL * done / total_);
    if (percent == shown_ || (percent < 100 && percent - shown_ < 2 && shown_ >= 0)) return;
    shown_ = percent;
    const int filled = kWidth * done / total_;
    width_ = std::fprintf(stderr, "\r%s: [%s%s] %3d%%  %d/%d %s", label_.c_str(), std::string(filled, '#').c_str(),
                          std::string(kWidth - filled, '-').c_str(), percent, done, total_, unit_.c_str());
    std::fflush(stderr);
    open_ = true;
}

void ProgressBar::finish(const std::string& detail, const std::string& result) {
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const int n = std::fprintf(stderr, "\r%s: %d %s in %.2f s (%.1f %s/s%s)%s", label_.c_str(), total_, unit_.c_str(), seconds,
                               seconds > 0 ? total_ / seconds : 0.0, unit_.c_str(), detail.c_str(), result.c_str());
    std::fprintf(stderr, "%s\n", std::string(static_cast<std::size_t>(std::max(0, width_ - n)), ' ').c_str());  // over the bar's tail
    open_ = false;
}

ProgressBar::~ProgressBar() {
    if (open_) std::fprintf(stderr, "\n");
}

}  // namespace marionette::cli
