#include "app/document/document.hpp"

#include <exception>
#include <filesystem>

#include "app/document/clip_commands.hpp"
#include "app/document/pose_commands.hpp"
#include "app/document/scene_commands.hpp"
#include "core/anim/clip_evaluation.hpp"
#include "core/io/keys/keys_file.hpp"
#include "core/io/pose_file.hpp"

namespace marionette::app {

bool samePlacement(const Placement& a, const Placement& b) {
    return a.position == b.position && a.rotationDegrees == b.rotationDegrees && a.scale == b.scale;
}

bool operator==(const InstanceLayout& a, const InstanceLayout& b) {
    return a.character == b.character && a.name == b.name && samePlacement(a.placement, b.placement) &&
           a.method == b.method && a.visible == b.visible;
}

InstanceLayout layoutOf(const Instance& instance) {
    return {&instance.character(), instance.name, instance.placement, instance.method, instance.visible};
}

Document::State Document::freshState(std::vector<CharacterPtr> characters, std::string sourceLabel) {
    State s;
    for (CharacterPtr& c : characters) {
        const Instance& instance = s.scene.instances.emplace_back(std::move(c));
        s.records.push_back({instance.pose(), {}});
        s.savedLayout.push_back(layoutOf(instance));
    }
    s.selection.reset(s.scene.size());
    s.sourceLabel = std::move(sourceLabel);
    return s;
}

Document::State Document::sceneState(Scene scene, std::string sourceLabel) {
    State s;
    for (const Instance& instance : scene.instances) {
        s.records.push_back({instance.pose(), instance.source.pose, instance.animation.clip});
        s.savedLayout.push_back(layoutOf(instance));
    }
    s.scene = std::move(scene);
    s.selection.reset(s.scene.size());
    s.sourceLabel = std::move(sourceLabel);
    return s;
}

Document::Document(CharacterPtr character, std::string sourceLabel, ClipPtr clip)
    : state_(freshState({std::move(character)}, std::move(sourceLabel))) {
    if (!clip) return;
    state_.scene.instances[0].animation.clip = clip;
    state_.records[0].savedClip = std::move(clip);
    resample();
}

Document::Document(Scene scene, std::string sourceLabel)
    : state_(sceneState(std::move(scene), std::move(sourceLabel))) {
    for (const Instance& i : state_.scene.instances)
        if (i.animation.clip) {
            resample();
            return;
        }
}

int Document::activeInstance() const {
    const int i = state_.selection.instance();
    if (i >= 0 && i < instanceCount()) return i;
    return instanceCount() > 0 ? 0 : -1;
}

// ---- saved or not -------------------------------------------------------------------------

bool Document::poseModified(int instance) const {
    const Instance& i = this->instance(instance);
    const InstanceRecord& r = record(instance);
    // A clip's instance: its clip is the content; playing it moves the pose, changing nothing.
    if (i.animation.clip || r.savedClip) return i.animation.clip != r.savedClip;
    if (r.comparedRevision != i.poseRevision()) {
        r.differs = !i.pose().nearlyEquals(r.savedPose);
        r.comparedRevision = i.poseRevision();
    }
    return r.differs;
}

bool Document::modified() const {
    if (int(state_.savedLayout.size()) != instanceCount()) return true;
    for (int i = 0; i < instanceCount(); ++i)
        if (poseModified(i) || !(layoutOf(instance(i)) == state_.savedLayout[i])) return true;
    return false;
}

void Document::markSaved() {
    state_.savedLayout.clear();
    for (int i = 0; i < instanceCount(); ++i) {
        state_.records[i].savedPose = instance(i).pose();
        state_.records[i].savedClip = instance(i).animation.clip;
        state_.records[i].comparedRevision = 0;
        state_.savedLayout.push_back(layoutOf(instance(i)));
    }
}

// ---- editing ----------------------------------------------------------------------------

void Document::perform(std::unique_ptr<Command> command) {
    if (autoKey) command = withAutoKey(*this, std::move(command));
    command->apply(*this);
    history_.push(std::move(command));
}

bool Document::undo() {
    Command* c = history_.stepBack();
    if (c) c->revert(*this);
    return c != nullptr;
}

bool Document::redo() {
    Command* c = history_.stepForward();
    if (c) c->apply(*this);
    return c != nullptr;
}

std::optional<std::string> Document::openModel(const AssetSpec& source) {
    CharacterPtr loaded;
    ClipPtr clip;
    try {
        const Asset asset = loadAsset(source);
        loaded = pickCharacter(asset, source);
        if (!asset.clips.empty()) clip = asset.clips.front();  // a BVH's motion, a glTF's first animation
    } catch (const std::exception& e) {
        return std::string(e.what());
    }
    openCharacter(std::move(loaded), source.describe(), source.model, std::move(clip));
    return std::nullopt;
}

void Document::openCharacter(CharacterPtr character, std::string sourceLabel, std::string model, ClipPtr clip) {
    const std::string label = "Open " + character->name;
    State fresh = freshState({std::move(character)}, std::move(sourceLabel));
    fresh.scene.instances[0].source.model = std::move(model);  // what a saved scene names
    if (clip) {
        fresh.scene.instances[0].animation.clip = clip;
        fresh.records[0].savedClip = clip;
    }
    history_.seal();
    perform(std::make_unique<ReplaceSceneCommand>(label, std::move(fresh)));
    history_.seal();
    resample();
}

std::optional<std::string> Document::loadPose(int instance, const std::string& path) {
    Pose loaded;
    try {
        loaded = readPose(path, this->instance(instance).character().skeleton);
    } catch (const std::exception& e) {
        return std::string(e.what());
    }
    history_.seal();
    perform(std::make_unique<LoadPoseCommand>(*this, instance, loaded, path));
    history_.seal();
    return std::nullopt;
}

std::optional<std::string> Document::savePose(int instance, const std::string& path) {
    const Instance& i = this->instance(instance);
    try {
        writePose(path, i.pose(), i.character().skeleton);
    } catch (const std::exception& e) {
        return std::string(e.what());
    }
    InstanceRecord& r = state_.records[instance];
    r.savedPose = i.pose();
    r.posePath = path;
    r.comparedRevision = 0;
    return std::nullopt;
}

// ---- animation ----------------------------------------------------------------------------

void Document::setTime(float time) {
    time_ = time;
    player_.apply(state_.scene, time_);
}

void Document::resample(int instance) {
    if (instance < 0) {
        player_.apply(state_.scene, time_);
        return;
    }
    Instance& i = state_.scene.instances.at(instance);
    const InstanceAnimation& a = i.animation;
    if (!a.clip) return;
    i.setPose(evaluateClip(*a.clip, i.character().skeleton, clipTime(time_ - a.timeOffset, a.clip->duration, a.loop)));
}

std::optional<std::string> Document::saveKeys(int instance, const std::string& path) {
    const Instance& i = this->instance(instance);
    if (!i.animation.clip) return std::string("no keyframes to save: set a key first (k)");
    try {
        writeKeys(path, *i.animation.clip, i.character().skeleton);
    } catch (const std::exception& e) {
        return std::string(e.what());
    }
    InstanceRecord& r = state_.records[instance];
    r.savedClip = i.animation.clip;
    r.keysPath = path;
    r.comparedRevision = 0;
    return std::nullopt;
}

std::optional<std::string> Document::loadKeys(int instance, const std::string& path) {
    ClipPtr clip;
    try {
        clip = std::make_shared<const Clip>(readKeys(path, &this->instance(instance).character().skeleton));
    } catch (const std::exception& e) {
        return std::string(e.what());
    }
    history_.seal();
    perform(ClipEdit::loaded(*this, instance, std::move(clip), path));
    history_.seal();
    return std::nullopt;
}

// ---- for commands -----------------------------------------------------------------------

void Document::insertInstance(int at, Instance instance, InstanceRecord record) {
    state_.scene.instances.insert(state_.scene.instances.begin() + at, std::move(instance));
    record.comparedRevision = 0;
    state_.records.insert(state_.records.begin() + at, std::move(record));
    state_.selection.instanceInserted(at);
    ++sceneRevision_;
}

std::pair<Instance, InstanceRecord> Document::removeInstance(int at) {
    auto& instances = state_.scene.instances;
    std::pair<Instance, InstanceRecord> out{std::move(instances.at(at)), std::move(state_.records.at(at))};
    instances.erase(instances.begin() + at);
    state_.records.erase(state_.records.begin() + at);
    state_.selection.instanceRemoved(at, instanceCount());
    ++sceneRevision_;
    return out;
}

void Document::replaceInstance(int at, Instance instance) {
    state_.scene.instances.at(at) = std::move(instance);
    state_.records[at].comparedRevision = 0;
    ++sceneRevision_;
}

void Document::swapState(State& other) {
    std::swap(state_, other);
    for (const InstanceRecord& r : state_.records) r.comparedRevision = 0;
    ++sceneRevision_;
}

}  // namespace marionette::app
