#include "app/auto_weights_job.hpp"

#include <gtest/gtest.h>

#include <atomic>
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

// A computation that runs until the job cancels it (through its progress callback), and
// says whether it was cancelled or gave up on its own after a few seconds.
struct Watched {
    std::atomic<bool> started{false}, cancelled{false}, gaveUp{false};
    AutoWeightsJob::Compute compute() {
        return [this](const Character&, const BoneHeatOptions& options) {
            started = true;
            const auto giveUp = std::chrono::steady_clock::now() + std::chrono::seconds(5);
            while (std::chrono::steady_clock::now() < giveUp) {
                try {
                    options.progress(0.5f);
                } catch (...) {
                    cancelled = true;
                    throw;
                }
                std::this_thread::sleep_for(std::chrono::milliseconds(1));
            }
            gaveUp = true;
            return BoneHeatResult{};
        };
    }
    void waitUntilStarted() const {
        while (!started) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
};

TEST(AutoWeightsJob, DestroyingARunningJobCancelsIt) {
    Watched watched;
    auto job = std::make_unique<AutoWeightsJob>(watched.compute());
    job->start(makeBuiltinCharacter("humanoid"));
    watched.waitUntilStarted();
    EXPECT_TRUE(job->running());
    job.reset();  // returns once the computation has stopped
    EXPECT_TRUE(watched.cancelled) << "the destructor waited for the computation instead of cancelling it";
    EXPECT_FALSE(watched.gaveUp);
}

TEST(AutoWeightsJob, ACancelledJobSaysSo) {
    Watched watched;
    AutoWeightsJob job(watched.compute());
    job.start(makeBuiltinCharacter("humanoid"));
    watched.waitUntilStarted();
    job.cancel();
    const AutoWeightsResult r = waitFor(job);
    EXPECT_TRUE(watched.cancelled);
    EXPECT_EQ(r.error, "cancelled");
    EXPECT_EQ(r.weights.vertexCount(), 0);
}

}  // namespace
}  // namespace marionette::app
