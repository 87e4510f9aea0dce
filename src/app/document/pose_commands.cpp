#include "app/document/pose_commands.hpp"

#include <filesystem>
#include <unordered_map>

namespace marionette::app {

bool sameTransform(const Transform& a, const Transform& b) {
    return a.translation == b.translation && a.rotation.coeffs() == b.rotation.coeffs() && a.scale == b.scale;
}

PoseEdit::PoseEdit(std::string label, int instance, std::vector<JointChange> changes, std::uint64_t gesture)
    : label_(std::move(label)), instance_(instance), changes_(std::move(changes)), gesture_(gesture) {}

std::unique_ptr<PoseEdit> PoseEdit::toPose(const Document& document, int instance, const Pose& after,
                                           std::string label, std::uint64_t gesture) {
    const Pose& now = document.instance(instance).pose();
    std::vector<JointChange> changes;
    for (int j = 0; j < now.size() && j < after.size(); ++j)
        if (!sameTransform(now[j], after[j])) changes.push_back({j, now[j], after[j]});
    return std::make_unique<PoseEdit>(std::move(label), instance, std::move(changes), gesture);
}

std::unique_ptr<PoseEdit> PoseEdit::oneJoint(const Document& document, JointRef joint, const Transform& after,
                                             std::string label, std::uint64_t gesture) {
    const Transform& now = document.instance(joint.instance).pose()[joint.joint];
    return std::make_unique<PoseEdit>(std::move(label), joint.instance,
                                      std::vector<JointChange>{{joint.joint, now, after}}, gesture);
}

void PoseEdit::write(Document& document, bool before) const {
    Instance& instance = document.instanceForEdit(instance_);
    Pose pose = instance.pose();
    for (const JointChange& c : changes_) pose[c.joint] = before ? c.before : c.after;
    instance.setPose(pose);
}

bool PoseEdit::mergeWith(const Command& next) {
    const auto* other = dynamic_cast<const PoseEdit*>(&next);
    if (!other || gesture_ == 0 || other->gesture_ != gesture_ || other->instance_ != instance_) return false;
    // The joints this edit already holds keep their first `before`; new ones join.
    std::unordered_map<int, std::size_t> at;
    for (std::size_t i = 0; i < changes_.size(); ++i) at[changes_[i].joint] = i;
    for (const JointChange& c : other->changes_) {
        if (auto it = at.find(c.joint); it != at.end()) changes_[it->second].after = c.after;
        else changes_.push_back(c);
    }
    label_ = other->label_;
    return true;
}

bool PoseEdit::changesNothing() const {
    for (const JointChange& c : changes_)
        if (!sameTransform(c.before, c.after)) return false;
    return true;
}

LoadPoseCommand::LoadPoseCommand(const Document& document, int instance, const Pose& loaded, std::string path)
    : edit_(*PoseEdit::toPose(document, instance, loaded, {})),
      path_(std::move(path)),
      previousPath_(document.record(instance).posePath),
      saved_(loaded),
      previousSaved_(document.record(instance).savedPose) {}

std::string LoadPoseCommand::label() const { return "Load pose " + std::filesystem::path(path_).filename().string(); }

void LoadPoseCommand::apply(Document& document) {
    edit_.apply(document);
    InstanceRecord& r = document.recordForEdit(edit_.instance());
    r.savedPose = saved_;
    r.posePath = path_;
    r.comparedRevision = 0;
}

void LoadPoseCommand::revert(Document& document) {
    edit_.revert(document);
    InstanceRecord& r = document.recordForEdit(edit_.instance());
    r.savedPose = previousSaved_;
    r.posePath = previousPath_;
    r.comparedRevision = 0;
}

std::size_t LoadPoseCommand::bytes() const {
    return sizeof(*this) + edit_.bytes() + (saved_.local.size() + previousSaved_.local.size()) * sizeof(Transform);
}

}  // namespace marionette::app
