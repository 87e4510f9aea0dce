// One posed instance of a character: its pose, its current joint-to-world transforms T_j
// and its skinned mesh. Several instances can share one Character.
//
// Changing the pose marks the instance dirty; update() (called by the accessors) redoes
// forward kinematics and skinning once, however many joints changed in between. Skinning
// runs the fast kernels (SIMD, on ThreadPool::shared()) with the chosen method.
#pragma once

#include "core/character.hpp"
#include "core/pose.hpp"
#include "core/skinning/fast_skinning.hpp"
#include "core/skinning/skinning.hpp"

namespace marionette {

class PosedCharacter {
public:
    explicit PosedCharacter(CharacterPtr character);

    const Character& character() const { return *character_; }
    const CharacterPtr& characterPtr() const { return character_; }

    const Pose& pose() const { return pose_; }
    void setPose(const Pose& pose);
    void resetPose();
    // The assignment's setJointTransform: sets only the rotation part of joint j's local
    // transform, R = Rz(rz) * Ry(ry) * Rx(rx).
    void setJointTransform(int joint, float rx, float ry, float rz);

    SkinningMethod skinningMethod() const { return method_; }
    void setSkinningMethod(SkinningMethod method);

    // Current joint-to-world T_j.
    const AffineList& jointToWorld();
    // M_j = T_j * B_j^-1.
    const AffineList& skinTransforms();
    // The skinned vertices, in the bind mesh's order.
    const std::vector<Vec3>& positions();
    // Unit smooth-shading normals: the bind mesh's vertex normals skinned with the current
    // method (see fast_skinning.hpp). Asking once makes every later update skin them too.
    const std::vector<Vec3>& vertexNormals();
    // Per-face unit normals made from the skinned triangles.
    const std::vector<Vec3>& faceNormals();

private:
    void update();
    const PackedSkin& packed();

    CharacterPtr character_;
    Pose pose_;
    SkinningMethod method_ = SkinningMethod::LinearBlend;
    bool dirty_ = true;
    bool normalsDirty_ = true;
    bool wantVertexNormals_ = false;
    bool haveVertexNormals_ = false;  // vertexNormals_ belongs to the current positions_
    AffineList world_, skin_;
    std::vector<Vec3> positions_, faceNormals_, vertexNormals_;
    // The compact weights the kernels read, built on first use and shared by copies.
    std::shared_ptr<const PackedSkin> packed_;
};

}  // namespace marionette
