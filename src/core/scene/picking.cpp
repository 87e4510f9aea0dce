#include "core/scene/picking.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace marionette {

namespace {

// The ray in an instance's character space; t keeps its meaning (the direction is not renormalized).
Ray intoCharacter(const Instance& instance, const Ray& ray) {
    if (instance.placement.isIdentity()) return ray;
    const Affine inverse = instance.worldMatrix().inverse();
    return {inverse * ray.origin, inverse.linear() * ray.direction};
}

// Where the ray first meets the sphere, or infinity.
float hitSphere(const Ray& ray, const Vec3& center, float radius) {
    const Vec3 m = ray.origin - center;
    const float a = ray.direction.squaredNorm(), b = m.dot(ray.direction), c = m.squaredNorm() - radius * radius;
    const float disc = b * b - a * c;
    if (a <= 0 || disc < 0) return std::numeric_limits<float>::infinity();
    const float root = std::sqrt(disc);
    float t = (-b - root) / a;
    if (t < 0) t = (-b + root) / a;
    return t >= 0 ? t : std::numeric_limits<float>::infinity();
}

// Where the ray first meets the capsule around segment p-q (radius r), or infinity: the
// nearest approach of the two lines, checked against the radius, caps as spheres.
float hitCapsule(const Ray& ray, const Vec3& p, const Vec3& q, float r) {
    float best = std::min(hitSphere(ray, p, r), hitSphere(ray, q, r));
    const Vec3 axis = q - p;
    const float length2 = axis.squaredNorm();
    if (length2 <= 0) return best;
    // The cylinder part: solve |(o + t d - p) x axis|^2 = r^2 |axis|^2.
    const Vec3 m = ray.origin - p;
    const Vec3 dx = ray.direction.cross(axis), mx = m.cross(axis);
    const float a = dx.squaredNorm(), b = dx.dot(mx), c = mx.squaredNorm() - r * r * length2;
    const float disc = b * b - a * c;
    if (a > 0 && disc >= 0) {
        const float root = std::sqrt(disc);
        for (float t : {(-b - root) / a, (-b + root) / a}) {
            if (t < 0) continue;
            const float along = (m + t * ray.direction).dot(axis) / length2;
            if (along >= 0 && along <= 1) {
                best = std::min(best, t);
                break;
            }
        }
    }
    return best;
}

}  // namespace

int dominantJoint(const Character& character, int triangle, const Vec3& barycentric) {
    const Triangle& tri = character.mesh.triangles[triangle];
    const SkinWeights& w = character.weights;
    int best = -1;
    float most = 0.0f;
    // Each joint that moves a corner: its weight blended over the three corners.
    for (int corner = 0; corner < 3; ++corner) {
        for (std::uint32_t k = w.offsets[tri[corner]]; k < w.offsets[tri[corner] + 1]; ++k) {
            const std::uint32_t joint = w.joints[k];
            float blended = 0.0f;
            for (int c = 0; c < 3; ++c) blended += barycentric[c] * w.weight(static_cast<int>(tri[c]), joint);
            if (blended > most || (blended == most && static_cast<int>(joint) < best)) {
                most = blended;
                best = static_cast<int>(joint);
            }
        }
    }
    return best;
}

std::optional<PickHit> ScenePicker::pickMesh(const Scene& scene, const Ray& ray, const SkinningMethod* methodOverride) {
    if (trees_.size() < scene.instances.size()) trees_.resize(scene.instances.size());
    std::optional<PickHit> best;
    for (int i = 0; i < scene.size(); ++i) {
        const Instance& instance = scene.instances[i];
        if (!instance.visible || !instance.character().hasMesh()) continue;
        const Character& c = instance.character();
        const SkinningMethod& method = methodOverride ? *methodOverride : *instance.method;
        Tree& tree = trees_[i];
        const std::vector<Vec3>& positions = instance.positions(method);
        if (tree.character != &c) {
            tree.bvh.build(positions, c.mesh.triangles);
        } else if (tree.revision != instance.poseRevision() || tree.method != &method) {
            tree.bvh.refit(positions);
        }
        tree.character = &c;
        tree.revision = instance.poseRevision();
        tree.method = &method;

        const Ray local = intoCharacter(instance, ray);
        const RayHit hit = tree.bvh.intersect(local.origin, local.direction, best ? best->t : std::numeric_limits<float>::infinity());
        if (!hit.valid()) continue;
        PickHit h;
        h.triangle = hit.triangle;
        h.t = hit.t;
        h.barycentric = Vec3(1.0f - hit.u - hit.v, hit.u, hit.v);
        h.point = ray.origin + hit.t * ray.direction;
        h.joint = {i, dominantJoint(c, hit.triangle, h.barycentric)};
        best = h;
    }
    return best;
}

std::optional<PickHit> ScenePicker::pickSkeleton(const Scene& scene, const Ray& ray,
                                                 const std::function<SkeletonPickSizes(const Instance&)>& sizes) const {
    // The joints first: a click on a joint's sphere picks it, even where one of its own bones
    // comes out of the sphere towards the eye. A bone picks its parent joint where it is the
    // nearest thing hit, and where the nearest sphere is not at one of its ends.
    std::optional<PickHit> best;
    float nearest = std::numeric_limits<float>::infinity();
    int sphereInstance = -1, sphereJoint = -1;
    auto take = [&](int instance, int joint, float t) {
        nearest = t;
        PickHit h;
        h.joint = {instance, joint};
        h.t = t;
        h.point = ray.origin + t * ray.direction;
        best = h;
    };
    for (int i = 0; i < scene.size(); ++i) {
        const Instance& instance = scene.instances[i];
        if (!instance.visible) continue;
        const AffineList& world = instance.jointWorld();
        const Ray local = intoCharacter(instance, ray);
        const float radius = sizes(instance).jointRadius;
        for (int j = 0; j < instance.character().skeleton.size(); ++j) {
            const float t = hitSphere(local, world[j].translation(), radius);
            if (t < nearest) {
                take(i, j, t);
                sphereInstance = i;
                sphereJoint = j;
            }
        }
    }
    for (int i = 0; i < scene.size(); ++i) {
        const Instance& instance = scene.instances[i];
        if (!instance.visible) continue;
        const Skeleton& s = instance.character().skeleton;
        const AffineList& world = instance.jointWorld();
        const Ray local = intoCharacter(instance, ray);
        const float radius = sizes(instance).boneRadius;
        for (int j = 0; j < s.size(); ++j) {
            const int parent = s.joint(j).parent;
            if (parent < 0) continue;
            if (i == sphereInstance && (j == sphereJoint || parent == sphereJoint)) continue;
            const float t = hitCapsule(local, world[parent].translation(), world[j].translation(), radius);
            if (t < nearest) take(i, parent, t);
        }
    }
    return best;
}

}  // namespace marionette
