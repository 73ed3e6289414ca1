#pragma once
//! \file One job at a time on a thread beside the caller's: `depict render` writes frame k
//! (PNG or EXR encoding, the atomic write) while it draws frame k + 1. The thread is started
//! by the first job and kept (its buffers, such as the EXR encoder's, stay warm from frame to
//! frame). A job's error is thrown to the caller by the next `run` or by `wait`.

#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <utility>

namespace depict {

class BackgroundJob {
  public:
    BackgroundJob() = default;
    BackgroundJob(const BackgroundJob&) = delete;
    BackgroundJob& operator=(const BackgroundJob&) = delete;
    //! Waits for the job in hand; an error it raises then is dropped (the caller is unwinding
    //! already, or did not ask: call wait() to see it).
    ~BackgroundJob();

    //! \brief Wait for the previous job, throw its error if it failed (this job is then not
    //! started), else start `job` and return at once.
    void run(std::function<void()> job);
    //! \brief Wait until no job runs; throw the error of the last one if it failed.
    void wait();

  private:
    void loop();
    void wait_idle(std::unique_lock<std::mutex>& lock);

    std::mutex mutex_;
    std::condition_variable changed_;
    std::function<void()> job_;
    bool busy_ = false, stop_ = false;
    std::exception_ptr error_;
    std::thread thread_;
};

}  // namespace depict
