// Edits of an instance's pose: a slider drag, reset, a loaded pose file, later an IK drag
// or a pose pasted from another instance. Each holds only the joints it changes (a slider
// moves one joint of a 200,000-joint chain; its command holds one joint, not the pose).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "app/document/command.hpp"
#include "app/document/document.hpp"

namespace marionette::app {

struct JointChange {
    int joint;
    Transform before, after;
};

// Bitwise equality of two transforms: what "changes nothing" and "reverts exactly" mean.
bool sameTransform(const Transform& a, const Transform& b);

class PoseEdit final : public Command {
public:
    // gesture: 0 never merges; edits with the same non-zero gesture (Document::newGesture)
    // and instance merge into one, so a drag from press to release undoes as one edit.
    PoseEdit(std::string label, int instance, std::vector<JointChange> changes, std::uint64_t gesture = 0);
    // The edit that takes `instance` of `document` to `after` (only the joints that differ).
    static std::unique_ptr<PoseEdit> toPose(const Document& document, int instance, const Pose& after,
                                            std::string label, std::uint64_t gesture = 0);
    // One joint set to `after`.
    static std::unique_ptr<PoseEdit> oneJoint(const Document& document, JointRef joint, const Transform& after,
                                              std::string label, std::uint64_t gesture = 0);

    std::string label() const override { return label_; }
    void apply(Document& document) override { write(document, false); }
    void revert(Document& document) override { write(document, true); }
    bool mergeWith(const Command& next) override;
    bool changesNothing() const override;
    std::size_t bytes() const override { return sizeof(*this) + changes_.capacity() * sizeof(JointChange) + label_.size(); }

    int instance() const { return instance_; }
    const std::vector<JointChange>& changes() const { return changes_; }

private:
    void write(Document& document, bool before) const;

    std::string label_;
    int instance_;
    std::vector<JointChange> changes_;  // each joint once
    std::uint64_t gesture_;
};

// Load pose: the pose change, and the file becomes the instance's saved pose and path.
class LoadPoseCommand final : public Command {
public:
    LoadPoseCommand(const Document& document, int instance, const Pose& loaded, std::string path);
    std::string label() const override;
    void apply(Document& document) override;
    void revert(Document& document) override;
    std::size_t bytes() const override;

private:
    PoseEdit edit_;
    std::string path_, previousPath_;
    Pose saved_, previousSaved_;
};

}  // namespace marionette::app
