#include "depict/core/background.h"

namespace depict {

BackgroundJob::~BackgroundJob() {
    {
        std::unique_lock<std::mutex> lock(mutex_);
        changed_.wait(lock, [&] { return !busy_; });
        stop_ = true;
    }
    changed_.notify_all();
    if (thread_.joinable()) thread_.join();
}

void BackgroundJob::wait_idle(std::unique_lock<std::mutex>& lock) {
    changed_.wait(lock, [&] { return !busy_; });
    if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
}

void BackgroundJob::run(std::function<void()> job) {
    {
        std::unique_lock<std::mutex> lock(mutex_);
        wait_idle(lock);
        job_ = std::move(job);
        busy_ = true;
        if (!thread_.joinable()) thread_ = std::thread([this] { loop(); });
    }
    changed_.notify_all();
}

void BackgroundJob::wait() {
    std::unique_lock<std::mutex> lock(mutex_);
    wait_idle(lock);
}

void BackgroundJob::loop() {
    std::unique_lock<std::mutex> lock(mutex_);
    for (;;) {
        changed_.wait(lock, [&] { return stop_ || job_; });
        if (!job_) return;  // stopped with nothing to do
        std::function<void()> job = std::exchange(job_, nullptr);
        lock.unlock();
        std::exception_ptr failed;
        try {
            job();
        } catch (...) {
            failed = std::current_exception();
        }
        job = nullptr;  // what the job held goes before the caller hears it is done
        lock.lock();
        error_ = failed;
        busy_ = false;
        changed_.notify_all();
    }
}

}  // namespace depict
