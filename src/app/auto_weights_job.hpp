// Computing automatic (bone heat) weights off the UI thread, so the window stays responsive
// and shows progress. One job at a time; a job whose character has since been replaced is
// simply discarded by the caller (the result names the character it was computed for).
#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "core/rig/character.hpp"
#include "core/weights/bone_heat.hpp"

namespace marionette::app {

struct AutoWeightsResult {
    CharacterPtr character;           // what the weights were computed for
    SkinWeights weights;              // valid when error is empty
    std::vector<std::string> notes;   // what bone heat did about an imperfect mesh
    std::string error;
    double seconds = 0.0;
};

class AutoWeightsJob {
public:
    // What the job runs: bone heat, unless a test gives something it can watch. It must
    // call options.progress now and then; the job cancels it by throwing from there.
    using Compute = std::function<BoneHeatResult(const Character&, const BoneHeatOptions&)>;
    explicit AutoWeightsJob(Compute compute = {});
    ~AutoWeightsJob();  // cancels a running job and waits for it
    AutoWeightsJob(const AutoWeightsJob&) = delete;
    AutoWeightsJob& operator=(const AutoWeightsJob&) = delete;

    // Starts computing weights for `character`'s skeleton and bind mesh; ignored while a job runs.
    void start(CharacterPtr character);
    bool running() const { return running_; }
    float progress() const { return progress_; }
    // The finished job's result, once.
    std::optional<AutoWeightsResult> takeResult();
    // Stops a running job soon (its result says "cancelled"); nothing if none runs.
    void cancel() { cancel_ = true; }

private:
    void join();

    Compute compute_;
    std::thread thread_;
    std::atomic<bool> running_{false};
    std::atomic<bool> cancel_{false};
    std::atomic<float> progress_{0.0f};
    std::mutex mutex_;
    std::optional<AutoWeightsResult> result_;
};

}  // namespace marionette::app
