#include "app/document/scene_commands.hpp"

#include <set>

namespace marionette::app {

std::size_t approximateBytes(const Character& c) {
    return c.mesh.positions.size() * 2 * sizeof(Vec3) + std::size_t(c.mesh.triangleCount()) * 3 * sizeof(int) +
           c.weights.joints.size() * (sizeof(float) + sizeof(std::uint32_t)) +
           std::size_t(c.skeleton.size()) * (sizeof(Transform) + sizeof(Affine) + 32);
}

ReplaceSceneCommand::ReplaceSceneCommand(std::string label, Document::State replacement)
    : label_(std::move(label)), other_(std::move(replacement)) {}

std::size_t ReplaceSceneCommand::bytes() const {
    // The characters this command keeps alive, counted once each, and the poses.
    std::set<const Character*> seen;
    std::size_t total = sizeof(*this);
    for (const Instance& i : other_.scene.instances) {
        if (seen.insert(&i.character()).second) total += approximateBytes(i.character());
        total += 3 * i.pose().local.size() * sizeof(Transform);  // pose, saved pose, caches
    }
    return total;
}

InsertInstanceCommand::InsertInstanceCommand(int at, Instance instance)
    : at_(at), instance_(std::move(instance)), record_{instance_.pose(), {}} {}

void InsertInstanceCommand::apply(Document& document) { document.insertInstance(at_, instance_, record_); }

void InsertInstanceCommand::revert(Document& document) { document.removeInstance(at_); }

void RemoveInstanceCommand::apply(Document& document) {
    selection_ = document.selection();
    auto [instance, record] = document.removeInstance(at_);
    name_ = instance.name;
    removed_.emplace(std::move(instance));
    record_ = std::move(record);
}

void RemoveInstanceCommand::revert(Document& document) {
    document.insertInstance(at_, *removed_, record_);
    document.selection() = selection_;
    removed_.reset();
}

InstanceProperties InstanceProperties::of(const Instance& instance) {
    return {instance.name, instance.placement, instance.method, instance.visible};
}

void InstanceProperties::writeTo(Instance& instance) const {
    instance.name = name;
    instance.placement = placement;
    instance.method = method;
    instance.visible = visible;
}

bool operator==(const InstanceProperties& a, const InstanceProperties& b) {
    return a.name == b.name && samePlacement(a.placement, b.placement) && a.method == b.method && a.visible == b.visible;
}

EditInstanceCommand::EditInstanceCommand(std::string label, const Document& document, int instance,
                                         InstanceProperties after, std::uint64_t gesture)
    : label_(std::move(label)),
      instance_(instance),
      before_(InstanceProperties::of(document.instance(instance))),
      after_(std::move(after)),
      gesture_(gesture) {}

bool EditInstanceCommand::mergeWith(const Command& next) {
    const auto* other = dynamic_cast<const EditInstanceCommand*>(&next);
    if (!other || gesture_ == 0 || other->gesture_ != gesture_ || other->instance_ != instance_) return false;
    after_ = other->after_;
    label_ = other->label_;
    return true;
}

}  // namespace marionette::app
