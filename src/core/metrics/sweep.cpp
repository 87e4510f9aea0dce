#include "core/metrics/sweep.hpp"

#include <stdexcept>
#include <string>

#include "core/scene/instance.hpp"

namespace marionette {

SweepResult sweepJoint(const CharacterPtr& character, const SweepSpec& spec) {
    const Skeleton& skeleton = character->skeleton;
    if (spec.joint < 0 || spec.joint >= skeleton.size())
        throw std::invalid_argument("sweep: no joint " + std::to_string(spec.joint));
    if (spec.axis < 0 || spec.axis > 2) throw std::invalid_argument("sweep: the axis is x, y or z");
    if (spec.steps < 2) throw std::invalid_argument("sweep: at least 2 steps");
    const Pose base = spec.base.size() == skeleton.size() ? spec.base : Pose::rest(skeleton);
    const auto basis = metricsBasis(*character);

    SweepResult result;
    result.nearJoints.push_back(spec.joint);
    if (skeleton.joint(spec.joint).parent >= 0) result.nearJoints.push_back(skeleton.joint(spec.joint).parent);
    result.byMethod.resize(spec.methods.size());
    Instance instance(character);
    instance.setCorrectives(spec.correctives);
    for (int step = 0; step < spec.steps; ++step) {
        const double degrees = spec.fromDegrees + (spec.toDegrees - spec.fromDegrees) * step / (spec.steps - 1);
        result.degrees.push_back(degrees);
        Pose pose = base;
        const float radians = static_cast<float>(degrees * 3.14159265358979323846 / 180.0);
        pose[spec.joint].rotation = base[spec.joint].rotation * Quat(Eigen::AngleAxisf(radians, Vec3::Unit(spec.axis)));
        instance.setPose(pose);
        for (std::size_t m = 0; m < spec.methods.size(); ++m) {
            const std::vector<Vec3>& posed = instance.positions(*spec.methods[m]);
            result.byMethod[m].push_back({basis->measure(posed), basis->measureNear(posed, result.nearJoints)});
        }
    }
    return result;
}

}  // namespace marionette
