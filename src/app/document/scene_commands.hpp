// Edits of the scene as a whole: opening a model (the scene replaced, undoable), and the
// edits a scene outliner makes: add, remove, rename, place, hide an instance, or change its
// skinning method. Each is one command.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "app/document/command.hpp"
#include "app/document/document.hpp"

namespace marionette::app {

// The whole document state swapped for another (File > Open, a dropped file, a scene file).
class ReplaceSceneCommand final : public Command {
public:
    ReplaceSceneCommand(std::string label, Document::State replacement);
    std::string label() const override { return label_; }
    void apply(Document& document) override { document.swapState(other_); }
    void revert(Document& document) override { document.swapState(other_); }
    std::size_t bytes() const override;

private:
    std::string label_;
    Document::State other_;  // the state not shown: the new one before apply, the old one after
};

class InsertInstanceCommand final : public Command {
public:
    // `record` defaults to the instance's pose as its saved pose.
    InsertInstanceCommand(int at, Instance instance);
    std::string label() const override { return "Add " + instance_.name; }
    void apply(Document& document) override;
    void revert(Document& document) override;

private:
    int at_;
    Instance instance_;
    InstanceRecord record_;
};

class RemoveInstanceCommand final : public Command {
public:
    explicit RemoveInstanceCommand(int at) : at_(at) {}
    std::string label() const override { return "Remove " + name_; }
    void apply(Document& document) override;
    void revert(Document& document) override;

private:
    int at_;
    std::string name_;
    std::optional<Instance> removed_;
    InstanceRecord record_;
    Selection selection_;  // as it was, so undo selects what was selected
};

// What an outliner edits on an instance, apart from its pose.
struct InstanceProperties {
    std::string name;
    Placement placement;
    const SkinningMethod* method = nullptr;
    bool visible = true;
    static InstanceProperties of(const Instance& instance);
    void writeTo(Instance& instance) const;
    friend bool operator==(const InstanceProperties&, const InstanceProperties&);
};

class EditInstanceCommand final : public Command {
public:
    // gesture as PoseEdit's: dragging a placement gizmo is one edit.
    EditInstanceCommand(std::string label, const Document& document, int instance, InstanceProperties after,
                        std::uint64_t gesture = 0);
    std::string label() const override { return label_; }
    void apply(Document& document) override { after_.writeTo(document.instanceForEdit(instance_)); }
    void revert(Document& document) override { before_.writeTo(document.instanceForEdit(instance_)); }
    bool mergeWith(const Command& next) override;
    bool changesNothing() const override { return before_ == after_; }

private:
    std::string label_;
    int instance_;
    InstanceProperties before_, after_;
    std::uint64_t gesture_;
};

// A rough size of what a character holds, for the history's memory bound.
std::size_t approximateBytes(const Character& character);

}  // namespace marionette::app
