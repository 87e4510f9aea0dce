// The undo history on its own, with a toy command that adds to an int: bounds, merging,
// sealing, what redo keeps.
#include "app/document/history.hpp"

#include <gtest/gtest.h>

#include "app/document/document.hpp"
#include "core/builtin/builtin_characters.hpp"

namespace marionette::app {
namespace {

int value = 0;  // what the toy commands edit

// Adds `delta` to `value`; merges with the next Add of the same group (0: never).
class Add final : public Command {
public:
    Add(int delta, int group = 0, std::size_t size = 100) : delta_(delta), group_(group), size_(size) {}
    std::string label() const override { return "Add " + std::to_string(delta_); }
    void apply(Document&) override { value += delta_; }
    void revert(Document&) override { value -= delta_; }
    bool mergeWith(const Command& next) override {
        const auto* n = dynamic_cast<const Add*>(&next);
        if (!n || group_ == 0 || n->group_ != group_) return false;
        delta_ += n->delta_;
        return true;
    }
    bool changesNothing() const override { return delta_ == 0; }
    std::size_t bytes() const override { return size_; }

private:
    int delta_, group_;
    std::size_t size_;
};

class HistoryTest : public ::testing::Test {
protected:
    void SetUp() override { value = 0; }
    Document& none() { return doc_; }  // the toy commands never touch it
    Document doc_{makeBuiltinCharacter("lamp"), "lamp"};
    void perform(History& h, std::unique_ptr<Command> c) {
        c->apply(none());
        h.push(std::move(c));
    }
    bool undo(History& h) {
        Command* c = h.stepBack();
        if (c) c->revert(none());
        return c;
    }
    bool redo(History& h) {
        Command* c = h.stepForward();
        if (c) c->apply(none());
        return c;
    }
};

TEST_F(HistoryTest, UndoAndRedoWalkTheEditsInOrder) {
    History h;
    perform(h, std::make_unique<Add>(1));
    perform(h, std::make_unique<Add>(10));
    EXPECT_EQ(value, 11);
    EXPECT_EQ(h.undoLabel(), "Add 10");
    EXPECT_TRUE(undo(h));
    EXPECT_EQ(value, 1);
    EXPECT_EQ(h.undoLabel(), "Add 1");
    EXPECT_EQ(h.redoLabel(), "Add 10");
    EXPECT_TRUE(undo(h));
    EXPECT_EQ(value, 0);
    EXPECT_FALSE(undo(h));
    EXPECT_FALSE(h.canUndo());
    EXPECT_TRUE(redo(h));
    EXPECT_TRUE(redo(h));
    EXPECT_EQ(value, 11);
    EXPECT_FALSE(redo(h));
}

TEST_F(HistoryTest, ANewEditForgetsWhatWasUndone) {
    History h;
    perform(h, std::make_unique<Add>(1));
    perform(h, std::make_unique<Add>(2));
    undo(h);
    perform(h, std::make_unique<Add>(5));
    EXPECT_FALSE(h.canRedo());
    EXPECT_EQ(h.undoCount(), 2u);
    EXPECT_EQ(h.bytes(), 200u) << "the forgotten redo's memory is given back";
}

TEST_F(HistoryTest, IsBoundedByTheNumberOfEdits) {
    History h(HistoryLimits{3, 1 << 20});
    for (int i = 1; i <= 5; ++i) perform(h, std::make_unique<Add>(i));
    EXPECT_EQ(h.undoCount(), 3u);
    while (undo(h)) {
    }
    EXPECT_EQ(value, 1 + 2) << "the two oldest edits can no longer be undone";
}

TEST_F(HistoryTest, IsBoundedByMemory) {
    History h(HistoryLimits{100, 1000});
    for (int i = 0; i < 4; ++i) perform(h, std::make_unique<Add>(1, 0, 400));
    EXPECT_EQ(h.undoCount(), 2u);
    EXPECT_LE(h.bytes(), 1000u);
    // An edit over the bound on its own is still kept: it is the one the user expects to undo.
    perform(h, std::make_unique<Add>(1, 0, 5000));
    EXPECT_EQ(h.undoCount(), 1u);
    EXPECT_TRUE(undo(h));
}

TEST_F(HistoryTest, EditsOfOneGestureMergeIntoOne) {
    History h;
    for (int i = 0; i < 10; ++i) perform(h, std::make_unique<Add>(1, 7));
    EXPECT_EQ(h.undoCount(), 1u);
    EXPECT_EQ(value, 10);
    undo(h);
    EXPECT_EQ(value, 0);
    redo(h);
    EXPECT_EQ(value, 10);
}

TEST_F(HistoryTest, SealingEndsAnEdit) {
    History h;
    perform(h, std::make_unique<Add>(1, 7));
    h.seal();
    perform(h, std::make_unique<Add>(1, 7));
    EXPECT_EQ(h.undoCount(), 2u);
}

TEST_F(HistoryTest, UndoSealsTheEditUnderIt) {
    History h;
    perform(h, std::make_unique<Add>(1, 7));
    perform(h, std::make_unique<Add>(1, 7));
    undo(h);
    redo(h);
    perform(h, std::make_unique<Add>(1, 7));
    EXPECT_EQ(h.undoCount(), 2u) << "a redone edit is finished: nothing merges into it";
}

TEST_F(HistoryTest, EditsThatChangeNothingAreDropped) {
    History h;
    perform(h, std::make_unique<Add>(0));
    EXPECT_FALSE(h.canUndo());
    perform(h, std::make_unique<Add>(3));
    // A drag that comes back to where it started leaves no edit behind.
    perform(h, std::make_unique<Add>(2, 9));
    perform(h, std::make_unique<Add>(-2, 9));
    EXPECT_EQ(h.undoCount(), 1u);
    EXPECT_EQ(h.undoLabel(), "Add 3");
    EXPECT_EQ(h.bytes(), 100u);
    perform(h, std::make_unique<Add>(1, 9));
    EXPECT_EQ(h.undoCount(), 2u) << "and the edit under it stays finished";
}

}  // namespace
}  // namespace marionette::app
