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
#include <exception>
#include <type_traits>
#include <mutex>
#include <thread>
#include <vector>

namespace sw {

// A reference to a loop body fn(begin, end), of any callable type, that allocates nothing (a
// std::function may, and a pass must not run out of memory halfway through its loops). The callable
// must outlive the reference: parallelFor's argument does.
class ChunkFn {
public:
    template <class F, class = std::enable_if_t<!std::is_same_v<std::decay_t<F>, ChunkFn>>>
    ChunkFn(F&& f)  // NOLINT: implicit, as std::function's
        : object_(const_cast<void*>(static_cast<const void*>(&f))),
          call_([](void* o, uint32_t b, uint32_t e) { (*static_cast<std::remove_reference_t<F>*>(o))(b, e); }) {}
    void operator()(uint32_t begin, uint32_t end) const { call_(object_, begin, end); }

private:
    void* object_;
    void (*call_)(void*, uint32_t, uint32_t);
};

class ThreadPool {
public:
    explicit ThreadPool(uint32_t threadCount);  // 0 = hardware concurrency
    ~ThreadPool();
    ThreadPool(const ThreadPool&) = delete;
    ThreadPool& operator=(const ThreadPool&) = delete;

    uint32_t threadCount() const { return uint32_t(workers_.size()) + 1; }
    /// The index of the calling thread in its pool, in [0, threadCount()): 0 on the thread that
    /// calls parallelFor (and on any thread outside a pool), i on worker i. For per-thread scratch
    /// set up before a loop, so that the loop itself allocates nothing.
    static uint32_t threadIndex();

    /// Calls fn(begin, end) over [0, count) split into chunks; returns when all are done. Below
    /// `serialBelow` items the calling thread does it all (not worth waking the others for small
    /// loops of cheap items; a loop of a few large items, such as blocks of particles, passes 2).
    /// An exception thrown by fn on any thread (std::bad_alloc when memory runs out) is caught
    /// there; once every chunk has ended, the first one is thrown again on the calling thread.
    void parallelFor(uint32_t count, ChunkFn fn, uint32_t serialBelow = 256);

private:
    void workerLoop(uint32_t index);
    void runChunk(uint32_t begin, uint32_t end);  // (*job_)(begin, end), keeping the first exception
    bool waitForJob(uint64_t seen);  // false when stopping

    std::vector<std::thread> workers_;
    std::mutex mutex_;
    std::condition_variable wake_;
    const ChunkFn* job_ = nullptr;  // published by generation_
    uint32_t jobCount_ = 0;
    std::atomic<uint64_t> generation_{0};
    std::atomic<uint32_t> pending_{0};
    std::atomic<bool> stop_{false};
    std::mutex failureMutex_;
    std::exception_ptr failure_;  // the job's first exception, under failureMutex_
};

}  // namespace sw
