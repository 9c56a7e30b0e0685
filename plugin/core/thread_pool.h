// A small fixed pool of worker threads for data-parallel loops. The range is cut into one
// contiguous chunk per thread; since every pass computes each particle independently, the result
// does not depend on the thread count.
//
// A substep runs some twenty loops back to back, so waking sleeping workers for each (tens of
// microseconds) would cost as much as the work in small scenes: workers spin briefly (pausing,
// then yielding the core) for the next loop before they block on a condition variable.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace sw {

class ThreadPool {
public:
    explicit ThreadPool(uint32_t threadCount);  // 0 = hardware concurrency
    ~ThreadPool();
    ThreadPool(const ThreadPool&) = delete;
    ThreadPool& operator=(const ThreadPool&) = delete;

    uint32_t threadCount() const { return uint32_t(workers_.size()) + 1; }

    /// Calls fn(begin, end) over [0, count) split into chunks; returns when all are done. Below
    /// `serialBelow` items the calling thread does it all (not worth waking the others for small
    /// loops of cheap items; a loop of a few large items, such as blocks of particles, passes 2).
    void parallelFor(uint32_t count, const std::function<void(uint32_t, uint32_t)>& fn, uint32_t serialBelow = 256);

private:
    void workerLoop(uint32_t index);
    bool waitForJob(uint64_t seen);  // false when stopping

    std::vector<std::thread> workers_;
    std::mutex mutex_;
    std::condition_variable wake_;
    const std::function<void(uint32_t, uint32_t)>* job_ = nullptr;  // published by generation_
    uint32_t jobCount_ = 0;
    std::atomic<uint64_t> generation_{0};
    std::atomic<uint32_t> pending_{0};
    std::atomic<bool> stop_{false};
};

}  // namespace sw
