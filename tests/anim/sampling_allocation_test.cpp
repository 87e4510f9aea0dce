// The sampling job allocates nothing per call once the pose has the skeleton's size: every
// operator new in this test binary is counted.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "anim_test_support.hpp"
#include "core/anim/sampling_job.hpp"

namespace {
std::atomic<long> allocations{0};
}

void* operator new(std::size_t size) {
    ++allocations;
    if (void* p = std::malloc(size ? size : 1)) return p;
    throw std::bad_alloc();
}
void* operator new(std::size_t size, std::align_val_t align) {
    ++allocations;
    if (void* p = std::aligned_alloc(static_cast<std::size_t>(align), (size + std::size_t(align) - 1) / std::size_t(align) * std::size_t(align)))
        return p;
    throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

using namespace marionette;
using namespace marionette::test;

TEST(SamplingJob, AllocatesNothingPerSample) {
    const Skeleton s = chainSkeleton(30);
    auto clip = std::make_shared<Clip>();
    for (int j = 0; j < 30; ++j) {
        JointTrack t;
        t.joint = j;
        for (int k = 0; k < 50; ++k) {
            t.rotation.times.push_back(k * 0.1f);
            t.rotation.values.push_back(quatFromEulerXYZ(Vec3(0.01f * k, 0.02f * j, 0)));
            t.translation.times.push_back(k * 0.1f);
            t.translation.values.emplace_back(0, 0.01f * k, 0);
        }
        clip->tracks.push_back(std::move(t));
    }
    clip->duration = 4.9f;
    ClipSampler sampler(clip, s);
    Pose pose;
    sampler.sample(0, pose);  // sizes the pose
    const long before = allocations.load();
    for (float t = 0; t < 5; t += 1.0f / 120) sampler.sample(t, pose);
    for (float t = 5; t > 0; t -= 0.37f) sampler.sample(t, pose);
    EXPECT_EQ(allocations.load() - before, 0);
}
