// Edits of an instance's clip (Instance::animation.clip): every key the timeline sets,
// deletes, drags or re-interpolates, a keyframe file loaded, a motion applied; and auto-key,
// which turns a pose edit into that pose edit plus the keys it implies. Clips are immutable
// and shared, so a command holds the clip before and the clip after, and undo is exact.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "app/document/command.hpp"
#include "app/document/document.hpp"
#include "app/document/pose_commands.hpp"

namespace marionette::app {

class ClipEdit final : public Command {
public:
    // The clip of `instance` becomes `after` (null: none) and the instance takes its pose at
    // the document's time; undo brings back the clip and the exact pose before. Edits with
    // the same non-zero gesture merge (a key dragged from press to release is one edit).
    ClipEdit(std::string label, const Document& document, int instance, ClipPtr after, std::uint64_t gesture = 0);
    // A clip read from a file: it also becomes the instance's saved clip, `path` its keys file.
    static std::unique_ptr<ClipEdit> loaded(const Document& document, int instance, ClipPtr clip, std::string path);

    std::string label() const override { return label_; }
    void apply(Document& document) override;
    void revert(Document& document) override;
    bool mergeWith(const Command& next) override;
    bool changesNothing() const override { return before_ == after_; }
    std::size_t bytes() const override;

    int instance() const { return instance_; }
    const ClipPtr& after() const { return after_; }

private:
    std::string label_;
    int instance_;
    ClipPtr before_, after_;
    Pose poseBefore_;
    std::uint64_t gesture_;
    bool fromFile_ = false;
    std::string path_, previousPath_;
    ClipPtr previousSaved_;
};

// A pose edit with auto-key on: the edit itself, and its joints keyed at the document's time
// on the instance's clip (a new clip when it has none). One undo takes back both; a drag is
// one edit, as the pose edit alone would be.
class AutoKeyedPoseEdit final : public Command {
public:
    AutoKeyedPoseEdit(const Document& document, std::unique_ptr<PoseEdit> edit);
    std::string label() const override { return edit_->label() + " (auto-key)"; }
    void apply(Document& document) override;
    void revert(Document& document) override;
    bool mergeWith(const Command& next) override;
    bool changesNothing() const override { return edit_->changesNothing() && before_ == after_; }
    std::size_t bytes() const override { return sizeof(*this) + edit_->bytes(); }

private:
    std::unique_ptr<PoseEdit> edit_;
    ClipPtr before_, after_;
};

// What Document::perform does with a command while auto-key is on: a PoseEdit becomes an
// AutoKeyedPoseEdit; anything else stays as it is.
std::unique_ptr<Command> withAutoKey(const Document& document, std::unique_ptr<Command> command);

}  // namespace marionette::app
