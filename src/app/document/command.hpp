// One edit of the document, undoable: every change the user makes to what the viewer would
// save (a slider drag, reset, load pose, open model; later an IK drag, a keyframe change, a
// scene edit, a sculpt stroke) is a Command that Document::perform applies and records on
// the History. Nothing else changes the document's scene.
//
// The contract:
//   - apply() takes the document from the state the command was made in to its result;
//     revert() takes it back, exactly (bit for bit: commands hold the values they replaced,
//     never a recomputation of them). apply() after revert() redoes, exactly.
//   - A command addresses instances and joints by index. The history is linear, so when a
//     command is reverted or re-applied, every later command has been reverted first and the
//     indices it holds mean what they meant when it was made.
//   - mergeWith() lets one user gesture (a drag over many frames) be one edit: the history
//     offers each new command to the one on top, which may absorb it.
#pragma once

#include <cstddef>
#include <string>

namespace marionette::app {

class Document;

class Command {
public:
    virtual ~Command() = default;

    // What the Edit menu says after "Undo" / "Redo": "Rotate l_elbow", "Open Model1".
    virtual std::string label() const = 0;
    virtual void apply(Document& document) = 0;
    virtual void revert(Document& document) = 0;

    // `next` was just applied on top of this command. Return true to absorb it: this command
    // then stands for both (reverting it undoes both), and `next` is dropped. The default
    // never merges.
    virtual bool mergeWith(const Command& next) {
        (void)next;
        return false;
    }
    // True when applying the command changes nothing (a drag that came back to where it
    // started); the history drops such commands.
    virtual bool changesNothing() const { return false; }
    // Roughly how much memory the command holds, for the history's memory bound.
    virtual std::size_t bytes() const { return sizeof(*this); }
};

}  // namespace marionette::app
