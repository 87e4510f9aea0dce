#include "app/status_line.hpp"

#include <cstdio>

namespace marionette::app {

void StatusLine::setTime(double now) {
    now_ = now;
    if (!text_.empty() && kind_ == Kind::Info && now_ - shownAt_ >= kInfoSeconds) text_.clear();
}

void StatusLine::show(std::string text, Kind kind) {
    text_ = std::move(text);
    kind_ = kind;
    shownAt_ = now_;
    // Problems also go to the terminal the viewer was started from, where they can be copied.
    if (kind != Kind::Info) std::fprintf(stderr, "%s\n", text_.c_str());
}

double StatusLine::secondsLeft() const {
    if (text_.empty() || kind_ != Kind::Info) return -1.0;
    return kInfoSeconds - (now_ - shownAt_);
}

}  // namespace marionette::app
