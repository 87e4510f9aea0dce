// Range-of-motion sweeps: one joint turned through a range of angles about one of its
// axes, every method measured at each step (deformation_metrics.hpp).
#pragma once

#include <memory>
#include <vector>

#include "core/metrics/deformation_metrics.hpp"
#include "core/pose/pose.hpp"
#include "core/skinning/skinning_method.hpp"

namespace marionette {

class PoseSpaceDeformer;

struct SweepSpec {
    int joint = 0;
    int axis = 0;  // 0, 1, 2: the joint's local x, y, z (on top of the base pose's rotation)
    double fromDegrees = 0, toDegrees = 90;
    int steps = 31;  // angles sampled, both ends included (at least 2)
    std::vector<const SkinningMethod*> methods;
    Pose base;  // the other joints (and this one's rotation before the sweep's); empty: rest
    std::shared_ptr<const PoseSpaceDeformer> correctives;  // applied on top of each method, or null
};

struct SweepMeasure {
    DeformationMetrics whole;
    MetricsBasis::Near near;  // the swept joint's region and its parent's
};

struct SweepResult {
    std::vector<double> degrees;                        // the angles, in order
    std::vector<int> nearJoints;                        // the joints "near" is made of
    std::vector<std::vector<SweepMeasure>> byMethod;    // [method][step]
};

// Throws std::invalid_argument for a joint out of range, an axis not 0..2 or fewer than 2 steps.
SweepResult sweepJoint(const CharacterPtr& character, const SweepSpec& spec);

}  // namespace marionette
