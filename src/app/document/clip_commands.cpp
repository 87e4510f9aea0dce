#include "app/document/clip_commands.hpp"

#include <filesystem>

#include "core/anim/clip_edit.hpp"

namespace marionette::app {

namespace {

std::size_t clipBytes(const ClipPtr& clip) {
    if (!clip) return 0;
    std::size_t n = sizeof(Clip);
    for (const JointTrack& t : clip->tracks)
        n += sizeof(JointTrack) + (t.translation.times.size() + t.scale.times.size()) * (sizeof(float) + sizeof(Vec3) + 1) +
             t.rotation.times.size() * (sizeof(float) + sizeof(Quat) + 1);
    return n;
}

}  // namespace

ClipEdit::ClipEdit(std::string label, const Document& document, int instance, ClipPtr after, std::uint64_t gesture)
    : label_(std::move(label)),
      instance_(instance),
      before_(document.instance(instance).animation.clip),
      after_(std::move(after)),
      poseBefore_(document.instance(instance).pose()),
      gesture_(gesture) {}

std::unique_ptr<ClipEdit> ClipEdit::loaded(const Document& document, int instance, ClipPtr clip, std::string path) {
    auto edit = std::make_unique<ClipEdit>("Load keyframes " + std::filesystem::path(path).filename().string(), document,
                                           instance, std::move(clip));
    edit->fromFile_ = true;
    edit->path_ = std::move(path);
    edit->previousPath_ = document.record(instance).keysPath;
    edit->previousSaved_ = document.record(instance).savedClip;
    return edit;
}

void ClipEdit::apply(Document& document) {
    document.instanceForEdit(instance_).animation.clip = after_;
    if (fromFile_) {
        InstanceRecord& r = document.recordForEdit(instance_);
        r.savedClip = after_;
        r.keysPath = path_;
    }
    document.resample(instance_);
}

void ClipEdit::revert(Document& document) {
    Instance& i = document.instanceForEdit(instance_);
    i.animation.clip = before_;
    i.setPose(poseBefore_);
    if (fromFile_) {
        InstanceRecord& r = document.recordForEdit(instance_);
        r.savedClip = previousSaved_;
        r.keysPath = previousPath_;
    }
}

bool ClipEdit::mergeWith(const Command& next) {
    const auto* other = dynamic_cast<const ClipEdit*>(&next);
    if (!other || gesture_ == 0 || other->gesture_ != gesture_ || other->instance_ != instance_ || other->fromFile_ || fromFile_)
        return false;
    after_ = other->after_;
    label_ = other->label_;
    return true;
}

std::size_t ClipEdit::bytes() const {
    return sizeof(*this) + clipBytes(before_) + clipBytes(after_) + poseBefore_.local.size() * sizeof(Transform);
}

AutoKeyedPoseEdit::AutoKeyedPoseEdit(const Document& document, std::unique_ptr<PoseEdit> edit)
    : edit_(std::move(edit)), before_(document.instance(edit_->instance()).animation.clip) {
    const Instance& instance = document.instance(edit_->instance());
    Pose pose = instance.pose();
    std::vector<int> joints;
    for (const JointChange& c : edit_->changes()) {
        pose[c.joint] = c.after;
        joints.push_back(c.joint);
    }
    Clip keyed = setKeys(before_ ? *before_ : Clip{"keys", 0, {}}, instance.character().skeleton, joints, pose, document.time());
    after_ = std::make_shared<const Clip>(std::move(keyed));
}

void AutoKeyedPoseEdit::apply(Document& document) {
    edit_->apply(document);
    document.instanceForEdit(edit_->instance()).animation.clip = after_;
}

void AutoKeyedPoseEdit::revert(Document& document) {
    document.instanceForEdit(edit_->instance()).animation.clip = before_;
    edit_->revert(document);
}

bool AutoKeyedPoseEdit::mergeWith(const Command& next) {
    const auto* other = dynamic_cast<const AutoKeyedPoseEdit*>(&next);
    if (!other || !edit_->mergeWith(*other->edit_)) return false;
    after_ = other->after_;
    return true;
}

std::unique_ptr<Command> withAutoKey(const Document& document, std::unique_ptr<Command> command) {
    if (auto* edit = dynamic_cast<PoseEdit*>(command.get())) {
        if (edit->instance() < 0 || edit->instance() >= document.instanceCount()) return command;
        command.release();
        return std::make_unique<AutoKeyedPoseEdit>(document, std::unique_ptr<PoseEdit>(edit));
    }
    return command;
}

}  // namespace marionette::app
