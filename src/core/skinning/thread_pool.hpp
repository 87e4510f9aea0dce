// A persistent pool of worker threads for data-parallel loops: the threads start once, in
// the constructor, and sleep between calls, so a call costs a wake-up, not a thread start.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace marionette {

class ThreadPool {
public:
    // threads: how many run a call's tasks, the calling thread included (at least 1).
    explicit ThreadPool(int threads);
    ~ThreadPool();
    ThreadPool(const ThreadPool&) = delete;
    ThreadPool& operator=(const ThreadPool&) = delete;

    int threadCount() const { return static_cast<int>(workers_.size()) + 1; }

    // Runs task(0) .. task(tasks - 1), task 0 on the calling thread and the others on the
    // workers, and returns when all are done. tasks <= threadCount(). Calls from several
    // threads are served one after the other. task must not throw (the skinning kernels
    // cannot): an exception on a worker would end the program.
    void run(int tasks, const std::function<void(int)>& task);

    // Splits [0, count) into at most threadCount() contiguous ranges of at least `grain`
    // items and runs body(begin, end) on each.
    void parallelFor(std::size_t count, std::size_t grain, const std::function<void(std::size_t, std::size_t)>& body);

    // One pool for the whole program, as many threads as the machine has cores.
    static ThreadPool& shared();

private:
    void workerLoop(int index);

    std::vector<std::thread> workers_;
    std::mutex callMutex_;  // one run() at a time
    std::mutex mutex_;
    std::condition_variable wake_, done_;
    std::uint64_t generation_ = 0;
    int tasks_ = 0;
    int pending_ = 0;
    const std::function<void(int)>* task_ = nullptr;
    bool stopping_ = false;
};

}  // namespace marionette
