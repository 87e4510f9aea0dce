#include "core/skinning/thread_pool.hpp"

#include <algorithm>
#include <cassert>

namespace marionette {

ThreadPool::ThreadPool(int threads) {
    for (int i = 1; i < std::max(threads, 1); ++i) workers_.emplace_back([this, i] { workerLoop(i); });
}

ThreadPool::~ThreadPool() {
    {
        std::lock_guard lock(mutex_);
        stopping_ = true;
    }
    wake_.notify_all();
    for (auto& t : workers_) t.join();
}

void ThreadPool::workerLoop(int index) {
    std::uint64_t seen = 0;
    for (;;) {
        const std::function<void(int)>* task = nullptr;
        {
            std::unique_lock lock(mutex_);
            wake_.wait(lock, [&] { return stopping_ || generation_ != seen; });
            if (stopping_) return;
            seen = generation_;
            if (index < tasks_) task = task_;
        }
        if (!task) continue;
        (*task)(index);
        std::lock_guard lock(mutex_);
        if (--pending_ == 0) done_.notify_one();
    }
}

void ThreadPool::run(int tasks, const std::function<void(int)>& task) {
    assert(tasks <= threadCount());
    if (tasks <= 0) return;
    if (tasks == 1) {
        task(0);
        return;
    }
    std::lock_guard call(callMutex_);
    {
        std::lock_guard lock(mutex_);
        task_ = &task;
        tasks_ = tasks;
        pending_ = tasks - 1;
        ++generation_;
    }
    wake_.notify_all();
    task(0);
    std::unique_lock lock(mutex_);
    done_.wait(lock, [&] { return pending_ == 0; });
    task_ = nullptr;
}

void ThreadPool::parallelFor(std::size_t count, std::size_t grain,
                             const std::function<void(std::size_t, std::size_t)>& body) {
    if (count == 0) return;
    const std::size_t byGrain = (count + std::max<std::size_t>(grain, 1) - 1) / std::max<std::size_t>(grain, 1);
    const int tasks = static_cast<int>(std::min<std::size_t>(byGrain, static_cast<std::size_t>(threadCount())));
    run(tasks, [&](int t) {
        const std::size_t begin = count * t / tasks, end = count * (t + 1) / tasks;
        body(begin, end);
    });
}

ThreadPool& ThreadPool::shared() {
    static ThreadPool pool(static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
    return pool;
}

}  // namespace marionette
