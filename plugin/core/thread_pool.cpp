#include "core/thread_pool.h"

namespace sw {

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
        stop_ = true;
    }
    wake_.notify_all();
    for (std::thread& t : workers_) t.join();
}

static void chunk(uint32_t count, uint32_t parts, uint32_t index, uint32_t& begin, uint32_t& end) {
    const uint64_t b = uint64_t(count) * index / parts;
    const uint64_t e = uint64_t(count) * (index + 1) / parts;
    begin = uint32_t(b);
    end = uint32_t(e);
}

void ThreadPool::parallelFor(uint32_t count, const std::function<void(uint32_t, uint32_t)>& fn) {
    const uint32_t parts = threadCount();
    if (parts == 1 || count < 256) {
        if (count) fn(0, count);
        return;
    }
    {
        std::lock_guard<std::mutex> lock(mutex_);
        job_ = &fn;
        jobCount_ = count;
        pending_ = parts - 1;
        ++generation_;
    }
    wake_.notify_all();
    uint32_t b, e;
    chunk(count, parts, 0, b, e);
    fn(b, e);
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait(lock, [this] { return pending_ == 0; });
    job_ = nullptr;
}

void ThreadPool::workerLoop(uint32_t index) {
    uint64_t seen = 0;
    for (;;) {
        const std::function<void(uint32_t, uint32_t)>* job;
        uint32_t count;
        {
            std::unique_lock<std::mutex> lock(mutex_);
            wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
            if (stop_) return;
            seen = generation_;
            job = job_;
            count = jobCount_;
        }
        uint32_t b, e;
        chunk(count, threadCount(), index, b, e);
        if (b < e) (*job)(b, e);
        {
            std::lock_guard<std::mutex> lock(mutex_);
            if (--pending_ == 0) done_.notify_one();
        }
    }
}

}  // namespace sw
