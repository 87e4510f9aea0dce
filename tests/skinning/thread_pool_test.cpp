// The persistent pool: every index of a parallel loop runs exactly once, the work is split
// over the threads asked for, and calls from several threads at once are served in turn.
#include <gtest/gtest.h>

#include <atomic>
#include <set>
#include <thread>

#include "core/skinning/thread_pool.hpp"

using namespace marionette;

TEST(ThreadPool, EveryIndexRunsExactlyOnce) {
    ThreadPool pool(3);
    for (std::size_t count : {0u, 1u, 2u, 7u, 1000u, 4097u}) {
        for (std::size_t grain : {1u, 3u, 100u, 5000u}) {
            std::vector<std::atomic<int>> hits(count);
            pool.parallelFor(count, grain, [&](std::size_t b, std::size_t e) {
                for (std::size_t i = b; i < e; ++i) ++hits[i];
            });
            for (std::size_t i = 0; i < count; ++i) ASSERT_EQ(hits[i].load(), 1) << count << " " << grain << " " << i;
        }
    }
}

TEST(ThreadPool, TasksRunOnDistinctThreadsAndTheCallerTakesTaskZero) {
    ThreadPool pool(3);
    for (int round = 0; round < 50; ++round) {
        std::mutex m;
        std::set<std::thread::id> ids;
        std::thread::id zero;
        std::atomic<int> started{0};
        pool.run(3, [&](int t) {
            // Wait until all three are in: only possible if they run at the same time.
            ++started;
            while (started.load() < 3) std::this_thread::yield();
            std::lock_guard lock(m);
            ids.insert(std::this_thread::get_id());
            if (t == 0) zero = std::this_thread::get_id();
        });
        ASSERT_EQ(ids.size(), 3u);
        ASSERT_EQ(zero, std::this_thread::get_id());
    }
}

TEST(ThreadPool, GrainLimitsTheNumberOfTasks) {
    ThreadPool pool(4);
    std::atomic<int> ranges{0};
    pool.parallelFor(10, 6, [&](std::size_t, std::size_t) { ++ranges; });
    EXPECT_EQ(ranges.load(), 2);  // 10 items, at least 6 a range
    ranges = 0;
    pool.parallelFor(1000, 1, [&](std::size_t, std::size_t) { ++ranges; });
    EXPECT_EQ(ranges.load(), 4);
}

TEST(ThreadPool, ConcurrentCallersAreServedInTurn) {
    ThreadPool pool(2);
    std::atomic<long> total{0};
    std::vector<std::thread> callers;
    for (int c = 0; c < 4; ++c)
        callers.emplace_back([&] {
            for (int i = 0; i < 200; ++i)
                pool.parallelFor(64, 1, [&](std::size_t b, std::size_t e) { total += static_cast<long>(e - b); });
        });
    for (auto& t : callers) t.join();
    EXPECT_EQ(total.load(), 4L * 200 * 64);
}

TEST(ThreadPool, OneThreadRunsInline) {
    ThreadPool pool(1);
    EXPECT_EQ(pool.threadCount(), 1);
    std::thread::id ran;
    pool.parallelFor(100, 1, [&](std::size_t, std::size_t) { ran = std::this_thread::get_id(); });
    EXPECT_EQ(ran, std::this_thread::get_id());
}
