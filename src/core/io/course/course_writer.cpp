#include "core/io/course/course_writer.hpp"

#include <stdexcept>

#include "core/io/atomic_file.hpp"
#include "core/io/course/attach_reader.hpp"
#include "core/io/number_format.hpp"
#include "core/io/obj/obj_writer.hpp"

namespace marionette {

namespace {

std::string quotedName(const Skeleton& s, int j) { return "'" + s.joint(j).name + "'"; }

// A translation-only skeleton with the same rest positions.
Skeleton translationOnly(const Skeleton& s) {
    std::vector<Joint> joints = s.joints();
    for (int j = 0; j < s.size(); ++j) {
        const int p = s.joint(j).parent;
        joints[std::size_t(j)].rest = Transform{};
        joints[std::size_t(j)].rest.translation =
            s.restWorld(j).translation() - (p >= 0 ? Vec3(s.restWorld(p).translation()) : Vec3::Zero());
    }
    return Skeleton::fromJoints(std::move(joints));
}

}  // namespace

std::string formatSkel(const Skeleton& s) {
    std::string out;
    for (const Joint& j : s.joints()) {
        for (int k = 0; k < 3; ++k) {
            appendShortest(out, j.rest.translation[k]);
            out += ' ';
        }
        out += std::to_string(j.parent);
        if (!j.name.empty()) {
            // A name with spaces would split into fields: the comment form keeps it whole.
            const bool plain = j.name.find_first_of(" \t#") == std::string::npos;
            out += plain ? " " + j.name : "  # " + j.name;
        }
        out += '\n';
    }
    return out;
}

Character courseCompatible(const Character& in, std::vector<std::string>& notes) {
    const Skeleton& s = in.skeleton;
    for (int j = 0; j < s.size(); ++j) {
        const Vec3 scale = s.joint(j).rest.scale;
        if ((scale - Vec3::Ones()).cwiseAbs().maxCoeff() > 1e-5f)
            throw std::invalid_argument(
                "joint " + std::to_string(j) + " " + quotedName(s, j) + " has the rest scale (" + shortest(scale.x()) + ", " +
                shortest(scale.y()) + ", " + shortest(scale.z()) +
                "): the course format holds joints as translations only, and no translation-only rig skins a scaled "
                "joint the same way. Write glTF instead (OUT.glb)");
    }
    Character c = in;
    c.derived = {};

    // Skinning in the course format uses the rest pose's inverses. The file's binds may
    // differ by one transform A for every weighted joint (the mesh was bound elsewhere):
    // then the mesh moves by A and nothing else changes.
    std::vector<char> weighted(std::size_t(s.size()), 0);
    for (std::uint32_t j : in.weights.joints) weighted[j] = 1;
    int reference = -1;
    Affine A = Affine::Identity();
    for (int j = 0; j < s.size(); ++j) {
        if (!weighted[std::size_t(j)]) continue;
        const Affine a = s.restWorld(j) * in.inverseBinds[std::size_t(j)];
        if (reference < 0) {
            reference = j;
            A = a;
            continue;
        }
        const float size = std::max(1.0f, A.matrix().cwiseAbs().maxCoeff());
        if ((a.matrix() - A.matrix()).cwiseAbs().maxCoeff() > 1e-4f * size)
            throw std::invalid_argument(
                "joint " + std::to_string(j) + " " + quotedName(s, j) + " was bound in another pose than joint " +
                std::to_string(reference) + " " + quotedName(s, reference) +
                " (their inverse bind matrices differ from the rest pose's in different ways): the course format has "
                "no bind matrices, and baking them would change the skinned result. Write glTF instead (OUT.glb)");
    }
    if (!A.matrix().isIdentity(1e-6f)) {
        for (Vec3& p : c.mesh.positions) p = A * p;
        notes.push_back("the mesh was bound away from the rest pose: moved into it (the skinned result is the same)");
    }

    int rotated = 0;
    for (const Joint& j : s.joints()) rotated += !j.rest.rotation.isApprox(Quat::Identity(), 1e-7f);
    if (rotated > 0) {
        c.skeleton = translationOnly(s);
        notes.push_back(std::to_string(rotated) +
                        " joints had rest rotations: baked into a translation-only rig with the same rest positions "
                        "(a pose turns the joints about world-aligned axes there)");
    }
    c.inverseBinds = inverseBindsFromRest(c.skeleton);

    // Joint 0 has no column in .attach: where it carries weight, a new joint 0 takes its place.
    bool zeroWeighted = false;
    for (std::uint32_t j : c.weights.joints) zeroWeighted |= j == 0;
    if (zeroWeighted) {
        std::vector<Joint> joints;
        Joint first;
        first.name = c.skeleton.joint(c.skeleton.root()).name + "_course0";
        first.parent = c.skeleton.root() + 1;
        joints.push_back(first);
        for (Joint j : c.skeleton.joints()) {
            if (j.parent >= 0) ++j.parent;
            joints.push_back(std::move(j));
        }
        c.skeleton = Skeleton::fromJoints(std::move(joints));
        c.inverseBinds = inverseBindsFromRest(c.skeleton);
        for (std::uint32_t& j : c.weights.joints) ++j;
        notes.push_back("joint 0 " + quotedName(s, 0) +
                        " carries weight, but .attach has no column for joint 0: a new unweighted joint 0 '" + first.name +
                        "' was put first, so every joint's index is one more than before");
    }
    return c;
}

void writeCourseFiles(const Character& in, const std::string& prefix, std::vector<std::string>& notes) {
    const Character c = courseCompatible(in, notes);
    const std::string skel = formatSkel(c.skeleton);
    writeFileAtomically(prefix + ".skel", skel);
    if (!c.hasMesh()) {
        notes.push_back("no mesh: wrote only " + prefix + ".skel");
        return;
    }
    writeObj(prefix + ".obj", c.mesh.positions, c.mesh.triangles, "marionette: rest mesh of " + c.name);
    writeAttach(prefix + ".attach", c.weights, c.skeleton.size());
}

}  // namespace marionette
