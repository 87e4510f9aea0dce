#include "app/auto_weights_job.hpp"

#include <chrono>
#include <exception>

namespace marionette::app {

namespace {
struct Cancelled {};  // thrown from the progress callback to stop bone heat early
}  // namespace

AutoWeightsJob::AutoWeightsJob(Compute compute) : compute_(std::move(compute)) {
    if (!compute_)
        compute_ = [](const Character& c, const BoneHeatOptions& o) { return computeBoneHeatWeights(c.skeleton, c.mesh, o); };
}

AutoWeightsJob::~AutoWeightsJob() {
    cancel_ = true;
    join();
}

void AutoWeightsJob::join() {
    if (thread_.joinable()) thread_.join();
}

void AutoWeightsJob::start(CharacterPtr character) {
    if (running_) return;
    join();  // a finished thread still needs joining
    cancel_ = false;
    progress_ = 0.0f;
    running_ = true;
    thread_ = std::thread([this, character = std::move(character)] {
        AutoWeightsResult r;
        r.character = character;
        const auto t0 = std::chrono::steady_clock::now();
        try {
            BoneHeatOptions options;
            options.progress = [this](float f) {
                if (cancel_) throw Cancelled{};
                progress_ = f;
            };
            BoneHeatResult heat = compute_(*character, options);
            r.weights = std::move(heat.weights);
            r.notes = std::move(heat.notes);
        } catch (const Cancelled&) {
            r.error = "cancelled";
        } catch (const std::exception& e) {
            r.error = e.what();
        }
        r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        {
            std::lock_guard<std::mutex> lock(mutex_);
            result_ = std::move(r);
        }
        running_ = false;
    });
}

std::optional<AutoWeightsResult> AutoWeightsJob::takeResult() {
    std::lock_guard<std::mutex> lock(mutex_);
    std::optional<AutoWeightsResult> out = std::move(result_);
    result_.reset();
    return out;
}

}  // namespace marionette::app
