// One posed instance of a character in a scene: a shared character, its own pose, its
// placement in the world, its skinning method and visibility. Many instances can share
// one Character (and its cached packed weights).
//
// What the pose implies is evaluated on demand and cached until the pose changes: forward
// kinematics runs once per change, and its T_j and M_j serve CPU skinning, GPU skinning
// and the skeleton drawing alike. The caches are the only thing a const Instance changes,
// so the renderer can draw a const scene.
#pragma once

#include <cstdint>
#include <optional>
#include <deque>
#include <memory>
#include <string>
#include <vector>

#include "core/anim/clip.hpp"
#include "core/pose/pose.hpp"
#include "core/psd/packed_corrected_rest.hpp"
#include "core/rig/character.hpp"
#include "core/scene/instance_source.hpp"
#include "core/scene/placement.hpp"
#include "core/skinning/skinning_method.hpp"

namespace marionette {

class PoseSpaceDeformer;  // core/psd/pose_space_deformer.hpp

// What animates an instance, if anything: its clip, sampled at (scene time - timeOffset)
// into its pose by whoever plays the scene (the viewer's timeline, `render` to video).
struct InstanceAnimation {
    ClipPtr clip;             // null: the pose is set by hand (sliders, IK, a pose file)
    float timeOffset = 0.0f;  // seconds: the clip's time 0 plays at scene time timeOffset
    bool loop = false;        // past the clip's end: loop, or hold the last key
};

class Instance {
public:
    explicit Instance(CharacterPtr character, std::string name = {});

    const Character& character() const { return *character_; }
    const CharacterPtr& characterPtr() const { return character_; }

    std::string name;  // defaults to the character's
    Placement placement;
    const SkinningMethod* method = &defaultSkinningMethod();
    bool visible = true;
    InstanceAnimation animation;
    // Its look over the character's materials: a base color (linear 0..1 each; none: the
    // material's) and an image for the texture (empty: the material's).
    std::optional<Vec3> color;
    std::string texture;
    // Where it came from (model, pose and clip files): what saving a scene writes back.
    InstanceSource source;

    const Pose& pose() const { return pose_; }
    // The pose must have one transform per joint (asserted).
    void setPose(const Pose& pose);
    void resetPose() { setPose(Pose::rest(character_->skeleton)); }
    // The assignment's setJointTransform: sets joint j's rotation to R = Rz(rz)*Ry(ry)*Rx(rx)
    // on top of its rest rotation; its translation and scale stay.
    void setJointTransform(int joint, float rx, float ry, float rz);
    // Changes with every change of the pose (or of the correctives): a cheap way to tell
    // whether the skinned mesh moved.
    std::uint64_t poseRevision() const { return revision_; }

    // Pose-space correctives (core/psd), applied on top of whichever method skins: the
    // rest mesh is corrected for the pose first. Null: none.
    const std::shared_ptr<const PoseSpaceDeformer>& correctives() const { return correctives_; }
    void setCorrectives(std::shared_ptr<const PoseSpaceDeformer> correctives);

    // Joint-to-world T_j in the character's space (placement not applied).
    const AffineList& jointWorld() const;
    // M_j = T_j * B_j^-1.
    const AffineList& skinTransforms() const;
    // The skinned vertices (character space, rest mesh order) under `method`, or under
    // another method (cached apart, for split views). The reference stays valid for the
    // instance's life (its contents follow the pose).
    const std::vector<Vec3>& positions() const { return positions(*method); }
    const std::vector<Vec3>& positions(const SkinningMethod& m) const;
    // Unit smooth-shading normals: the rest normals skinned by the method.
    const std::vector<Vec3>& vertexNormals() const { return vertexNormals(*method); }
    const std::vector<Vec3>& vertexNormals(const SkinningMethod& m) const;
    // Per-face unit normals of the skinned triangles (under `method`).
    const std::vector<Vec3>& faceNormals() const;

    // Character space to world space.
    Affine worldMatrix() const { return placement.matrix(); }
    // How many times forward kinematics has run: once per pose change, however often asked.
    int forwardKinematicsRuns() const { return fkRuns_; }

private:
    struct Skinned {
        const SkinningMethod* method;
        std::uint64_t revision = 0;
        bool withNormals = false;
        std::vector<Vec3> positions, normals;
        PackedCorrectedRest correctedRest;  // the correctives' rest mesh, kept between poses
    };
    Skinned& skinned(const SkinningMethod& m, bool withNormals) const;

    CharacterPtr character_;
    std::shared_ptr<const PoseSpaceDeformer> correctives_;
    Pose pose_;
    std::uint64_t revision_ = 1;

    mutable std::uint64_t fkRevision_ = 0;
    mutable int fkRuns_ = 0;
    mutable AffineList world_, skin_;
    mutable std::deque<Skinned> skinned_;  // a deque: what positions(m) returned stays valid as methods are added
    mutable std::uint64_t faceRevision_ = 0;
    mutable const SkinningMethod* faceMethod_ = nullptr;
    mutable std::vector<Vec3> faceNormals_;
};

}  // namespace marionette
