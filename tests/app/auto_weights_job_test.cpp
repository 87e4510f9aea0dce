#include "app/auto_weights_job.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "core/builtin/builtin_characters.hpp"

namespace marionette::app {
namespace {

// Waits for the job; no time limit is asserted (ctest's timeout catches a hang).
AutoWeightsResult waitFor(AutoWeightsJob& job) {
    for (;;) {
        if (auto r = job.takeResult()) return *r;
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
}

TEST(AutoWeightsJob, ComputesWeightsForTheCharacterItWasGiven) {
    const CharacterPtr c = makeBuiltinCharacter("humanoid");
    AutoWeightsJob job;
    job.start(c);
    const AutoWeightsResult r = waitFor(job);
    EXPECT_FALSE(job.running());
    EXPECT_TRUE(r.error.empty()) << r.error;
    // The viewer applies a result only to the character it was computed for: the same pointer.
    EXPECT_EQ(r.character, c);
    ASSERT_EQ(r.weights.vertexCount(), c->mesh.vertexCount());
    // (Partition of unity is bone heat's own contract, tested in tests/weights.)
    for (int v = 0; v < r.weights.vertexCount(); ++v) ASSERT_GT(r.weights.influenceCount(v), 0) << "vertex " << v;
    EXPECT_FALSE(job.takeResult().has_value()) << "a result is handed out once";
}

TEST(AutoWeightsJob, DestroyingARunningJobCancelsIt) {
    auto job = std::make_unique<AutoWeightsJob>();
    job->start(makeBuiltinCharacter("humanoid"));
    job.reset();  // must return (cancelled or finished), not hang or crash
    SUCCEED();
}

}  // namespace
}  // namespace marionette::app
