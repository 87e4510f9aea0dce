#include "core/posed_character.hpp"

#include <cassert>

namespace marionette {

PosedCharacter::PosedCharacter(CharacterPtr character)
    : character_(std::move(character)), pose_(Pose::identity(character_->skeleton.size())) {}

void PosedCharacter::setPose(const Pose& pose) {
    assert(pose.size() == character_->skeleton.size());
    pose_ = pose;
    dirty_ = true;
}

void PosedCharacter::resetPose() { setPose(Pose::identity(character_->skeleton.size())); }

void PosedCharacter::setJointTransform(int joint, float rx, float ry, float rz) {
    assert(joint >= 0 && joint < pose_.size());
    pose_.setEuler(joint, Vec3(rx, ry, rz));
    dirty_ = true;
}

void PosedCharacter::setSkinningMethod(SkinningMethod method) {
    if (method == method_) return;
    method_ = method;
    dirty_ = true;
}

void PosedCharacter::update() {
    if (!dirty_) return;
    forwardKinematics(character_->skeleton, pose_, world_);
    skinningTransforms(world_, character_->skeleton.inverseBinds(), skin_);
    skin(packed(), method_, skin_, positions_, wantVertexNormals_ ? &vertexNormals_ : nullptr);
    haveVertexNormals_ = wantVertexNormals_;
    dirty_ = false;
    normalsDirty_ = true;
}

const PackedSkin& PosedCharacter::packed() {
    if (!packed_) packed_ = std::make_shared<const PackedSkin>(PackedSkin::fromCharacter(*character_));
    return *packed_;
}

const AffineList& PosedCharacter::jointToWorld() {
    update();
    return world_;
}

const AffineList& PosedCharacter::skinTransforms() {
    update();
    return skin_;
}

const std::vector<Vec3>& PosedCharacter::positions() {
    update();
    return positions_;
}

const std::vector<Vec3>& PosedCharacter::vertexNormals() {
    wantVertexNormals_ = true;
    if (!haveVertexNormals_) dirty_ = true;
    update();
    return vertexNormals_;
}

const std::vector<Vec3>& PosedCharacter::faceNormals() {
    update();
    if (normalsDirty_) {
        marionette::faceNormals(positions_, character_->mesh.triangles, faceNormals_);
        normalsDirty_ = false;
    }
    return faceNormals_;
}

}  // namespace marionette
