// A small fixed pool of worker threads for data-parallel loops. The range is cut into one
// contiguous chunk per thread; since every pass computes each particle independently, the result
// does not depend on the thread count.
#pragma once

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

    /// Calls fn(begin, end) over [0, count) split into chunks; returns when all are done.
    void parallelFor(uint32_t count, const std::function<void(uint32_t, uint32_t)>& fn);

private:
    void workerLoop(uint32_t index);

    std::vector<std::thread> workers_;
    std::mutex mutex_;
    std::condition_variable wake_, done_;
    const std::function<void(uint32_t, uint32_t)>* job_ = nullptr;
    uint32_t jobCount_ = 0;
    uint64_t generation_ = 0;
    uint32_t pending_ = 0;
    bool stop_ = false;
};

}  // namespace sw
