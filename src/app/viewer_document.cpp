#include "app/viewer_document.hpp"

#include <exception>

#include "core/io/pose_io.hpp"

namespace marionette::app {

ViewerDocument::ViewerDocument(CharacterPtr character, std::string sourceLabel) {
    setCharacter(std::move(character), std::move(sourceLabel));
}

std::optional<std::string> ViewerDocument::openModel(const ModelSource& source) {
    CharacterPtr loaded;
    try {
        loaded = loadCharacter(source);
    } catch (const std::exception& e) {
        return std::string(e.what());
    }
    setCharacter(std::move(loaded), source.describe());
    return std::nullopt;
}

void ViewerDocument::setCharacter(CharacterPtr character, std::string sourceLabel) {
    file_ = std::move(character);
    automatic_.reset();
    automaticNotes_.clear();
    sourceLabel_ = std::move(sourceLabel);
    pose_ = Pose::identity(file_->skeleton.size());
    euler_.assign(pose_.size(), Vec3::Zero());
    poseModified_ = false;
    posePath_.clear();
    weightSource_ = WeightSource::File;
    if (comparison_ == Comparison::WeightSources) comparison_ = Comparison::None;
    rebuildInstances();
}

void ViewerDocument::setJointEuler(int joint, const Vec3& euler) {
    pose_.setEuler(joint, euler);
    euler_[joint] = euler;
    poseModified_ = true;
    for (auto& instance : instances_) instance.setPose(pose_);
}

void ViewerDocument::setPose(const Pose& pose) {
    pose_ = pose;
    euler_.resize(pose_.size());
    for (int j = 0; j < pose_.size(); ++j) euler_[j] = pose_.euler(j);
    poseModified_ = true;
    for (auto& instance : instances_) instance.setPose(pose_);
}

void ViewerDocument::resetPose() {
    if (pose_.isIdentity()) return;  // nothing to lose, nothing changed
    setPose(Pose::identity(file_->skeleton.size()));
}

std::optional<std::string> ViewerDocument::loadPose(const std::string& path) {
    Pose loaded;
    try {
        loaded = readPose(path, file_->skeleton.size());
    } catch (const std::exception& e) {
        return std::string(e.what());
    }
    setPose(loaded);
    poseModified_ = false;
    posePath_ = path;
    return std::nullopt;
}

std::optional<std::string> ViewerDocument::savePose(const std::string& path) {
    try {
        writePose(path, pose_, file_->skeleton);
    } catch (const std::exception& e) {
        return std::string(e.what());
    }
    poseModified_ = false;
    posePath_ = path;
    return std::nullopt;
}

void ViewerDocument::setSkinningMethod(SkinningMethod method) {
    method_ = method;
    rebuildInstances();
}

void ViewerDocument::setAutomaticWeights(SkinWeights weights, std::vector<std::string> notes) {
    auto withWeights = std::make_shared<Character>(*file_);
    withWeights->weights = std::move(weights);
    withWeights->warnings.clear();
    validateCharacter(*withWeights, "automatic weights");
    automatic_ = std::move(withWeights);
    automaticNotes_ = std::move(notes);
    rebuildInstances();
}

void ViewerDocument::setWeightSource(WeightSource source) {
    if (source == WeightSource::Automatic && !automatic_) return;
    weightSource_ = source;
    rebuildInstances();
}

void ViewerDocument::setComparison(Comparison comparison) {
    if (comparison == Comparison::WeightSources && !automatic_) return;
    comparison_ = comparison;
    rebuildInstances();
}

CharacterPtr ViewerDocument::characterFor(WeightSource source) const {
    return source == WeightSource::Automatic && automatic_ ? automatic_ : file_;
}

void ViewerDocument::rebuildInstances() {
    struct Spec {
        std::string label;
        CharacterPtr character;
        SkinningMethod method;
    };
    std::vector<Spec> specs;
    const char* weightsName = weightSource_ == WeightSource::Automatic ? "automatic weights" : "file weights";
    switch (comparison_) {
        case Comparison::None:
            specs.push_back({std::string(method_ == SkinningMethod::DualQuaternion ? "DQS" : "LBS") + ", " + weightsName,
                             characterFor(weightSource_), method_});
            break;
        case Comparison::SkinningMethods:
            specs.push_back({std::string("LBS, ") + weightsName, characterFor(weightSource_), SkinningMethod::LinearBlend});
            specs.push_back({std::string("DQS, ") + weightsName, characterFor(weightSource_), SkinningMethod::DualQuaternion});
            break;
        case Comparison::WeightSources: {
            const std::string method = method_ == SkinningMethod::DualQuaternion ? "DQS" : "LBS";
            specs.push_back({method + ", file weights", file_, method_});
            specs.push_back({method + ", automatic weights", automatic_, method_});
            break;
        }
    }
    instances_.clear();
    labels_.clear();
    methods_.clear();
    for (auto& spec : specs) {
        PosedCharacter& instance = instances_.emplace_back(spec.character);
        instance.setSkinningMethod(spec.method);
        instance.setPose(pose_);
        labels_.push_back(std::move(spec.label));
        methods_.push_back(spec.method);
    }
}

std::vector<Pane> ViewerDocument::panes() {
    std::vector<Pane> out;
    for (std::size_t i = 0; i < instances_.size(); ++i) out.push_back({labels_[i], &instances_[i], methods_[i]});
    return out;
}

}  // namespace marionette::app
