// The viewer's messages: one line (wrapped) in a fixed place at the bottom of the window, so
// a message never pushes the panel's widgets around. Information clears itself after a few
// seconds; errors and warnings stay until the next message or until dismissed.
#pragma once

#include <string>

namespace marionette::app {

class StatusLine {
public:
    enum class Kind { Info, Warning, Error };
    static constexpr double kInfoSeconds = 6.0;

    // `now`: seconds on any steady clock (the viewer's frame time).
    void setTime(double now);
    void info(std::string text) { show(std::move(text), Kind::Info); }
    void warning(std::string text) { show(std::move(text), Kind::Warning); }
    void error(std::string text) { show(std::move(text), Kind::Error); }
    void show(std::string text, Kind kind);
    void dismiss() { text_.clear(); }

    bool empty() const { return text_.empty(); }
    const std::string& text() const { return text_; }
    Kind kind() const { return kind_; }
    // Seconds until the message clears itself; negative when it will not.
    double secondsLeft() const;

private:
    std::string text_;
    Kind kind_ = Kind::Info;
    double now_ = 0, shownAt_ = 0;
};

}  // namespace marionette::app
