#include "core/scene/instance.hpp"

#include <cassert>

#include "core/pose/forward_kinematics.hpp"
#include "core/psd/pose_space_deformer.hpp"

namespace marionette {

Instance::Instance(CharacterPtr character, std::string name_)
    : name(std::move(name_)), character_(std::move(character)), pose_(Pose::rest(character_->skeleton)) {
    if (name.empty()) name = character_->name;
}

void Instance::setPose(const Pose& pose) {
    assert(pose.size() == character_->skeleton.size());
    pose_ = pose;
    ++revision_;
}

void Instance::setCorrectives(std::shared_ptr<const PoseSpaceDeformer> correctives) {
    assert(!correctives || &correctives->character() == character_.get());
    correctives_ = std::move(correctives);
    ++revision_;
}

void Instance::setJointTransform(int joint, float rx, float ry, float rz) {
    assert(joint >= 0 && joint < pose_.size());
    setJointEuler(character_->skeleton, pose_, joint, Vec3(rx, ry, rz));
    ++revision_;
}

const AffineList& Instance::jointWorld() const {
    if (fkRevision_ != revision_) {
        forwardKinematics(character_->skeleton, pose_, world_);
        skinningTransforms(world_, character_->inverseBinds, skin_);
        fkRevision_ = revision_;
        ++fkRuns_;
    }
    return world_;
}

const AffineList& Instance::skinTransforms() const {
    jointWorld();
    return skin_;
}

Instance::Skinned& Instance::skinned(const SkinningMethod& m, bool withNormals) const {
    Skinned* entry = nullptr;
    for (Skinned& s : skinned_)
        if (s.method == &m) entry = &s;
    if (!entry) entry = &skinned_.emplace_back(Skinned{&m, 0, false, {}, {}, {}});
    if (entry->revision != revision_ || (withNormals && !entry->withNormals)) {
        // Once normals are asked for, every later update skins them too.
        entry->withNormals = entry->withNormals || withNormals;
        entry->positions.resize(character_->mesh.positions.size());
        entry->normals.resize(entry->withNormals ? entry->positions.size() : 0);
        std::span<const float> rest;
        if (correctives_) {
            correctives_->correctedRestPacked(m, pose_, entry->correctedRest);
            rest = entry->correctedRest.positions;
        }
        m.skin({*character_, skinTransforms(), {}, rest}, {entry->positions, entry->normals}, {});
        entry->revision = revision_;
    }
    return *entry;
}

const std::vector<Vec3>& Instance::positions(const SkinningMethod& m) const { return skinned(m, false).positions; }

const std::vector<Vec3>& Instance::vertexNormals(const SkinningMethod& m) const { return skinned(m, true).normals; }

const std::vector<Vec3>& Instance::faceNormals() const {
    const std::vector<Vec3>& p = positions();
    if (faceRevision_ != revision_ || faceMethod_ != method) {
        marionette::faceNormals(p, character_->mesh.triangles, faceNormals_);
        faceRevision_ = revision_;
        faceMethod_ = method;
    }
    return faceNormals_;
}

}  // namespace marionette
