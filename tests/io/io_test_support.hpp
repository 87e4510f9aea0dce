// What the interchange tests share: a scratch folder, skinned positions of a character under
// a pose, comparisons relative to the bounding box diagonal, and a folder where the tests
// leave every glTF they export for the validator test (MARIONETTE_GLTF_EXPORTS).
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "core/io/asset_spec.hpp"
#include "core/pose/pose.hpp"
#include "core/scene/instance.hpp"
#include "random_draws.hpp"

namespace iotest {

using namespace marionette;

// A fresh folder under the build's temporary space, removed by the test's end.
class ScratchDir {
public:
    ScratchDir() {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        path_ = std::filesystem::temp_directory_path() /
                ("marionette-io-" + std::string(info ? info->name() : "test") + "-" + std::to_string(std::random_device{}()));
        std::filesystem::create_directories(path_);
    }
    ~ScratchDir() { std::filesystem::remove_all(path_); }
    std::string operator/(const std::string& name) const { return (path_ / name).string(); }
    std::string str() const { return path_.string(); }

private:
    std::filesystem::path path_;
};

// Where exported glTF files are kept for the validator (or "" when the variable is unset).
inline std::string exportPath(const std::string& name) {
    const char* dir = std::getenv("MARIONETTE_GLTF_EXPORTS");
    if (!dir || !*dir) return "";
    std::filesystem::create_directories(dir);
    return std::string(dir) + "/" + name;
}

inline std::vector<Vec3> skinned(const CharacterPtr& c, const Pose& pose) {
    Instance i(c);
    i.setPose(pose);
    return i.positions();
}

inline float diagonal(const std::vector<Vec3>& p) {
    const Bounds b = boundsOf(p);
    return std::max((b.max - b.min).norm(), 1e-12f);
}

// Largest distance between corresponding points, relative to a's bounding box diagonal.
inline double relativeError(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
    EXPECT_EQ(a.size(), b.size());
    double worst = 0;
    for (std::size_t v = 0; v < std::min(a.size(), b.size()); ++v) worst = std::max(worst, double((a[v] - b[v]).norm()));
    return worst / diagonal(a);
}

// A pose that turns every joint by up to `amount` radians about a random axis on top of its
// rest rotation, and moves and scales some.
inline Pose randomPose(const Skeleton& s, unsigned seed, float amount = 0.7f, bool translateAndScale = false) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    Pose pose = Pose::rest(s);
    for (int j = 0; j < s.size(); ++j) {
        setJointEuler(s, pose, j, amount * drawVec3(u, rng));
        if (translateAndScale && j % 3 == 1) {
            pose[j].translation += 0.05f * drawVec3(u, rng);
            pose[j].scale = Vec3::Constant(1.0f + 0.2f * u(rng));
        }
    }
    return pose;
}

}  // namespace iotest
