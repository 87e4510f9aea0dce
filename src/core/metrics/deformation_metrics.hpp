// Artifact metrics: how much a skinning method distorts the rest mesh in a pose.
//
//  - volume: the signed volume of the mesh's closed parts (mesh_parts.hpp), against rest;
//  - joint regions: each joint's region is the part of the surface whose vertices it
//    dominates (is the heaviest joint of): a triangle belongs to the dominant joint of two
//    or three of its corners (of all three differ, to the joint heaviest over them). The
//    region's volume is that of its surface closed over each of its cuts by a fan from the
//    cut's centroid, so it is the volume of that piece of the solid: it keeps its value
//    when the region moves rigidly, and loses what a collapse at its cut (the candy
//    wrapper) takes. Two regions that share a whole cut share its cap, so on a closed mesh
//    the regions' volumes add up to the mesh's;
//  - edge-length strain |l / l_rest - 1| over the mesh's edges: max, mean, 95th percentile;
//  - triangle area change |A / A_rest - 1|: max, mean, 95th percentile;
//  - normal deviation: the largest angle between a face's normal and the same face's under
//    a reference method's result, which face that is, and how many faces turn by more than
//    90 degrees (flip) against the reference.
#pragma once

#include <memory>
#include <span>
#include <string>
#include <vector>

#include "core/math.hpp"
#include "core/metrics/mesh_parts.hpp"
#include "core/rig/character.hpp"

namespace marionette {

struct Spread {
    double max = 0, mean = 0, p95 = 0;
};

struct RegionVolume {
    int joint = -1;
    double restVolume = 0, volume = 0;
    double change() const { return restVolume != 0 ? volume / restVolume - 1.0 : 0.0; }
};

struct DeformationMetrics {
    double restVolume = 0, volume = 0;  // of the closed parts
    double volumeChange() const { return restVolume != 0 ? volume / restVolume - 1.0 : 0.0; }
    std::vector<RegionVolume> regions;  // joints that dominate some vertex, in index order
    Spread strain, areaChange;
    double maxNormalDeviationDegrees = 0;  // against the reference; 0 without one
    int worstNormalFace = -1;              // the face of that deviation (a triangle index); -1 without one
    int flippedFaces = 0;                  // faces whose normal turns by more than 90 degrees against the reference
};

// What the metrics compare against, computed once per character from its rest mesh.
class MetricsBasis {
public:
    explicit MetricsBasis(const Character& character);

    const Character& character() const { return character_; }
    const MeshParts& parts() const { return parts_; }
    double restVolume() const { return restVolume_; }
    const std::vector<std::pair<std::uint32_t, std::uint32_t>>& edges() const { return edges_; }
    // The dominant joint of each vertex (-1 without weights).
    const std::vector<int>& dominantJoint() const { return dominant_; }

    // The metrics of `posed` (one position per vertex). reference: another method's result
    // in the same pose, for the normal deviation; empty for none.
    DeformationMetrics measure(std::span<const Vec3> posed, std::span<const Vec3> reference = {}) const;

    // Per vertex: the mean strain |l / l_rest - 1| of its edges (0 for a vertex on none).
    void vertexStrain(std::span<const Vec3> posed, std::vector<float>& out) const;

    // Near some joints (their regions together: a joint and its parent hold the blend
    // around the joint between them): the regions' summed volume at rest and posed, and
    // the strain of the edges whose two ends those joints dominate.
    struct Near {
        double restVolume = 0, volume = 0;
        double volumeChange() const { return restVolume != 0 ? volume / restVolume - 1.0 : 0.0; }
        Spread strain;
    };
    Near measureNear(std::span<const Vec3> posed, const std::vector<int>& joints) const;

private:
    struct Region {
        int joint = -1;
        std::vector<std::uint32_t> triangles;
        // Its cuts: each a set of directed boundary edges (a, b) of the region's triangles,
        // closed by triangles (centroid of the cut's vertices, b, a).
        std::vector<std::vector<std::pair<std::uint32_t, std::uint32_t>>> cuts;
        std::vector<std::vector<std::uint32_t>> cutVertices;
        double restVolume = 0;
    };
    double regionVolume(std::span<const Vec3> p, const Region& region) const;

    const Character& character_;
    MeshParts parts_;
    double restVolume_ = 0;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> edges_;  // unique, a < b
    std::vector<float> restLength_, restArea_;
    std::vector<int> dominant_;
    std::vector<Region> regions_;  // in joint order
};

// The character's basis, built on first use and cached on it (Character::derived).
std::shared_ptr<const MetricsBasis> metricsBasis(const Character& character);

}  // namespace marionette
