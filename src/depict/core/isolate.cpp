#include "depict/core/isolate.h"

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define DEPICT_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
#define DEPICT_SANITIZED 1
#endif
#endif

#ifdef DEPICT_SANITIZED
#include <sanitizer/common_interface_defs.h>
#endif

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <new>

namespace depict {
namespace {

// Status bytes the child writes first.
constexpr char kOk = 'K', kFailed = 'E', kNoMemory = 'M', kSanitizer = 'S';

#ifdef DEPICT_SANITIZED
// A sanitizer report in the child is a bug in depict's code, not a damaged input: the child
// says so before it dies, and the parent turns it into an InternalError, not an InputError.
int g_child_fd = -1;
void on_sanitizer_death() {
    const char status = kSanitizer;
    if (g_child_fd >= 0) (void)!::write(g_child_fd, &status, 1);
}
#endif

// Everything, or give up (the parent went away: nothing more to do).
void write_all(int fd, const char* p, std::size_t n) {
    while (n > 0) {
        const ssize_t w = ::write(fd, p, n);
        if (w < 0 && errno == EINTR) continue;
        if (w <= 0) return;
        p += w, n -= static_cast<std::size_t>(w);
    }
}

[[noreturn]] void child(int fd, const std::function<std::string()>& work,
                        const IsolateLimits& limits) {
#ifdef DEPICT_SANITIZED
    g_child_fd = fd;
    __sanitizer_set_death_callback(&on_sanitizer_death);  // its report stays on stderr
#else
    // The work's own diagnostics (a library's assertion text) would only repeat, less clearly,
    // the error the parent reports.
    const int null = ::open("/dev/null", O_WRONLY);
    if (null >= 0) ::dup2(null, 2), ::close(null);
#endif
    if (limits.bytes > 0) {
        rlimit r{};
        r.rlim_cur = r.rlim_max = limits.bytes;
        ::setrlimit(RLIMIT_AS, &r);
    }
    std::string out;
    char status = kOk;
    try {
        out = work();
    } catch (const std::bad_alloc&) {
        status = kNoMemory, out = "out of memory";
    } catch (const std::exception& e) {
        status = kFailed, out = e.what();
    } catch (...) {
        status = kFailed, out = "unknown error";
    }
    write_all(fd, &status, 1);
    write_all(fd, out.data(), out.size());
    ::close(fd);
    ::_exit(0);  // no destructors, no atexit handlers of the parent's state
}

std::string signal_name(int sig) {
    const char* s = ::strsignal(sig);
    return std::string(s ? s : "signal") + " (signal " + std::to_string(sig) + ")";
}

}  // namespace

std::string run_isolated(const std::function<std::string()>& work, const IsolateLimits& limits) {
    int fds[2];
    if (::pipe(fds) != 0)
        throw IsolateError(IsolateError::Kind::Failed,
                           std::string("cannot make a pipe: ") + std::strerror(errno));
    const pid_t pid = ::fork();
    if (pid < 0) {
        ::close(fds[0]), ::close(fds[1]);
        throw IsolateError(IsolateError::Kind::Failed,
                           std::string("cannot start a process: ") + std::strerror(errno));
    }
    if (pid == 0) {
        ::close(fds[0]);
        child(fds[1], work, limits);
    }
    ::close(fds[1]);
    using clock = std::chrono::steady_clock;
    const auto deadline =
        clock::now() + std::chrono::duration_cast<clock::duration>(
                           std::chrono::duration<double>(std::max(limits.seconds, 0.0)));
    std::string got;
    bool timed_out = false;
    char buf[1 << 16];
    for (;;) {
        const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline -
                                                                                clock::now());
        if (left.count() <= 0) {
            timed_out = true;
            break;
        }
        pollfd p{fds[0], POLLIN, 0};
        const int r = ::poll(&p, 1, static_cast<int>(std::min<long long>(left.count(), 1 << 30)));
        if (r < 0 && errno == EINTR) continue;
        if (r == 0) continue;  // the deadline is checked above
        const ssize_t n = ::read(fds[0], buf, sizeof buf);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) break;  // the child closed its end
        got.append(buf, static_cast<std::size_t>(n));
    }
    ::close(fds[0]);
    if (timed_out) ::kill(pid, SIGKILL);
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    if (timed_out)
        throw IsolateError(IsolateError::Kind::Timeout,
                           "took longer than " + std::to_string(limits.seconds).substr(0, 5) +
                               " s");
    if (WIFSIGNALED(status))
        throw IsolateError(IsolateError::Kind::Crashed,
                           "the reader crashed: " + signal_name(WTERMSIG(status)));
    if (!got.empty() && got[0] == kSanitizer)
        throw InternalError("a sanitizer stopped the isolated work (its report is above)");
    if (got.empty())
        throw IsolateError(IsolateError::Kind::Crashed, "the reader ended without a result");
    const char kind = got[0];
    got.erase(0, 1);
    if (kind == kOk) return got;
    if (kind == kNoMemory)
        throw IsolateError(IsolateError::Kind::OutOfMemory,
                           "ran out of memory (limit " +
                               std::to_string(limits.bytes >> 20) + " MiB)");
    throw IsolateError(IsolateError::Kind::Failed, got);
}

bool sanitized_build() {
#ifdef DEPICT_SANITIZED
    return true;
#else
    return false;
#endif
}

void ByteWriter::u64(unsigned long long v) {
    for (int i = 0; i < 8; ++i) out_ += static_cast<char>((v >> (8 * i)) & 0xFF);
}
void ByteWriter::bytes(const void* p, std::size_t n) {
    out_.append(static_cast<const char*>(p), n);
}

void ByteReader::need(unsigned long long count, std::size_t item_size) const {
    const std::size_t left = in_.size() - at_;
    if (item_size > 0 && count > left / item_size)
        throw std::runtime_error("truncated result (" + std::to_string(count) + " items of " +
                                 std::to_string(item_size) + " bytes, " + std::to_string(left) +
                                 " bytes left)");
}
void ByteReader::copy(void* dst, std::size_t n) {
    if (n > 0) std::memcpy(dst, in_.data() + at_, n);
    at_ += n;
}
unsigned long long ByteReader::u64() {
    need(1, 8);
    unsigned long long v = 0;
    for (int i = 0; i < 8; ++i)
        v |= static_cast<unsigned long long>(static_cast<unsigned char>(in_[at_ + i])) << (8 * i);
    at_ += 8;
    return v;
}
std::string ByteReader::str() {
    const unsigned long long n = u64();
    need(n, 1);
    std::string s(in_.data() + at_, static_cast<std::size_t>(n));
    at_ += static_cast<std::size_t>(n);
    return s;
}

}  // namespace depict
