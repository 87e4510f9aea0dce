// Errors that come from outside the program: bad files, bad arguments.
// Every reader throws InputError naming `file:line: what is wrong`, so a user can go
// straight to the offending line. Programming errors stay asserts.
#pragma once

#include <stdexcept>
#include <string>

namespace marionette {

class InputError : public std::runtime_error {
public:
    // line = 0 means the problem is with the file as a whole (missing, empty, wrong row count).
    InputError(std::string file, int line, const std::string& what)
        : std::runtime_error(format(file, line, what)), file_(std::move(file)), line_(line) {}

    const std::string& file() const { return file_; }
    int line() const { return line_; }

private:
    static std::string format(const std::string& file, int line, const std::string& what);
    std::string file_;
    int line_;
};

}  // namespace marionette
