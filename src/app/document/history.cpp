#include "app/document/history.hpp"

namespace marionette::app {

void History::push(std::unique_ptr<Command> done) {
    for (const auto& c : undone_) bytes_ -= c->bytes();
    undone_.clear();
    if (!sealed_ && !done_.empty()) {
        Command& top = *done_.back();
        const std::size_t before = top.bytes();
        if (top.mergeWith(*done)) {
            bytes_ = bytes_ - before + top.bytes();
            if (top.changesNothing()) {
                bytes_ -= top.bytes();
                done_.pop_back();
                sealed_ = true;  // what was under it is a finished edit
            }
            trim();
            return;
        }
    }
    if (done->changesNothing()) return;
    bytes_ += done->bytes();
    done_.push_back(std::move(done));
    sealed_ = false;
    trim();
}

void History::trim() {
    // The newest edit stays even when it alone is over the memory bound: it is what the user
    // just did and expects to undo.
    while (done_.size() > 1 && (done_.size() > limits_.commands || bytes_ > limits_.bytes)) {
        bytes_ -= done_.front()->bytes();
        done_.pop_front();
    }
    if (limits_.commands == 0 && !done_.empty()) {
        bytes_ -= done_.front()->bytes();
        done_.pop_front();
    }
}

Command* History::stepBack() {
    sealed_ = true;
    if (done_.empty()) return nullptr;
    undone_.push_back(std::move(done_.back()));
    done_.pop_back();
    return undone_.back().get();
}

Command* History::stepForward() {
    sealed_ = true;
    if (undone_.empty()) return nullptr;
    done_.push_back(std::move(undone_.back()));
    undone_.pop_back();
    return done_.back().get();
}

void History::clear() {
    done_.clear();
    undone_.clear();
    bytes_ = 0;
    sealed_ = true;
}

}  // namespace marionette::app
