#include "core/thread_pool.h"

#include <algorithm>

#if defined(__x86_64__) || defined(_M_X64) || defined(__i386__)
#include <immintrin.h>
#define SW_PAUSE() _mm_pause()
#else
#define SW_PAUSE() std::this_thread::yield()
#endif

namespace sw {
namespace {

constexpr int kPauseSpins = 512;  // short waits: a few microseconds of pause instructions
constexpr int kYieldSpins = 128;  // then give the core away, up to tens of microseconds

void chunk(uint32_t count, uint32_t parts, uint32_t index, uint32_t& begin, uint32_t& end) {
    begin = uint32_t(uint64_t(count) * index / parts);
    end = uint32_t(uint64_t(count) * (index + 1) / parts);
}

// Spins until done() holds or the spin budget runs out; returns done().
template <class Done>
bool spinUntil(Done&& done) {
    for (int k = 0; k < kPauseSpins; ++k) {
        if (done()) return true;
        SW_PAUSE();
    }
    for (int k = 0; k < kYieldSpins; ++k) {
        if (done()) return true;
        std::this_thread::yield();
    }
    return done();
}

thread_local uint32_t tThreadIndex = 0;

}  // namespace

uint32_t ThreadPool::threadIndex() { return tThreadIndex; }

ThreadPool::ThreadPool(uint32_t threadCount) {
    if (threadCount == 0) {
        threadCount = std::thread::hardware_concurrency();
        if (threadCount == 0) threadCount = 1;
    }
    for (uint32_t i = 1; i < threadCount; ++i) workers_.emplace_back([this, i] { workerLoop(i); });
}

ThreadPool::~ThreadPool() {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        stop_.store(true);
    }
    wake_.notify_all();
    for (std::thread& t : workers_) t.join();
}

void ThreadPool::parallelFor(uint32_t count, ChunkFn fn, uint32_t serialBelow) {
    const uint32_t parts = threadCount();
    if (parts == 1 || count < std::max(serialBelow, 2u)) {
        if (count) fn(0, count);
        return;
    }
    job_ = &fn;
    jobCount_ = count;
    pending_.store(parts - 1, std::memory_order_relaxed);
    {
        // Under the lock, so that a worker about to block cannot miss the new generation.
        std::lock_guard<std::mutex> lock(mutex_);
        generation_.fetch_add(1, std::memory_order_release);
    }
    wake_.notify_all();
    uint32_t b, e;
    chunk(count, parts, 0, b, e);
    runChunk(b, e);
    auto done = [this] { return pending_.load(std::memory_order_acquire) == 0; };
    while (!spinUntil(done)) {
    }
    job_ = nullptr;
    if (failure_) {  // every chunk has ended: nothing else touches failure_ now
        std::exception_ptr failure = std::move(failure_);
        failure_ = nullptr;
        std::rethrow_exception(failure);
    }
}

void ThreadPool::runChunk(uint32_t begin, uint32_t end) {
    try {
        (*job_)(begin, end);
    } catch (...) {
        std::lock_guard<std::mutex> lock(failureMutex_);
        if (!failure_) failure_ = std::current_exception();
    }
}

bool ThreadPool::waitForJob(uint64_t seen) {
    auto ready = [&] { return stop_.load(std::memory_order_relaxed) || generation_.load(std::memory_order_acquire) != seen; };
    if (!spinUntil(ready)) {
        std::unique_lock<std::mutex> lock(mutex_);
        wake_.wait(lock, ready);
    }
    return !stop_.load(std::memory_order_relaxed);
}

void ThreadPool::workerLoop(uint32_t index) {
    tThreadIndex = index;
    uint64_t seen = 0;
    while (waitForJob(seen)) {
        seen = generation_.load(std::memory_order_acquire);
        uint32_t b, e;
        chunk(jobCount_, threadCount(), index, b, e);
        if (b < e) runChunk(b, e);
        pending_.fetch_sub(1, std::memory_order_acq_rel);
    }
}

}  // namespace sw
