// The undo history: the commands done (newest last) and the commands undone (redo), bounded
// by a number of commands and by the memory they hold; past either bound the oldest edits
// are forgotten. Doing something new forgets what was undone.
//
// Merging: a command pushed while the one on top is still open (no undo, redo or seal()
// since) is offered to it through Command::mergeWith, so a drag is one edit. seal() ends
// that: the next command starts a new edit whatever it is.
#pragma once

#include <cstddef>
#include <deque>
#include <memory>
#include <string>

#include "app/document/command.hpp"

namespace marionette::app {

struct HistoryLimits {
    std::size_t commands = 256;
    std::size_t bytes = std::size_t(256) << 20;  // 256 MiB: a 200,000-joint pose is ~17 MB a reset
};

class History {
public:
    explicit History(HistoryLimits limits = {}) : limits_(limits) {}

    // Records `done`, a command already applied: merged into the top one if it takes it,
    // else appended. Commands that change nothing are dropped (and a merge that leaves the
    // top changing nothing removes it). Clears the redo list.
    void push(std::unique_ptr<Command> done);
    // The next push starts a new edit.
    void seal() { sealed_ = true; }

    bool canUndo() const { return !done_.empty(); }
    bool canRedo() const { return !undone_.empty(); }
    // Labels for the Edit menu; empty when there is nothing.
    std::string undoLabel() const { return canUndo() ? done_.back()->label() : std::string(); }
    std::string redoLabel() const { return canRedo() ? undone_.back()->label() : std::string(); }

    // The command to revert (the caller reverts it), moved to the redo list. nullptr if none.
    Command* stepBack();
    // The command to re-apply (the caller applies it), moved back to the done list.
    Command* stepForward();

    void clear();
    std::size_t undoCount() const { return done_.size(); }
    std::size_t redoCount() const { return undone_.size(); }
    std::size_t bytes() const { return bytes_; }
    const HistoryLimits& limits() const { return limits_; }

private:
    void trim();

    HistoryLimits limits_;
    std::deque<std::unique_ptr<Command>> done_;    // oldest first
    std::deque<std::unique_ptr<Command>> undone_;  // the next redo last
    std::size_t bytes_ = 0;                        // of both lists
    bool sealed_ = true;
};

}  // namespace marionette::app
