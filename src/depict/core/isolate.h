#pragma once
//! \file Running untrusted work in a child process with a time and memory limit (the mesh
//! importers: a third-party parser that can loop, exhaust memory or abort on a damaged file).
//! The child computes a byte string and sends it back through a pipe; whatever it does — a
//! hang, an out-of-memory, a crash — the parent gets either those bytes or an IsolateError.

#include <cstddef>
#include <functional>
#include <string>

#include "depict/core/error.h"

namespace depict {

struct IsolateLimits {
    double seconds = 10.0;  //!< wall-clock time for the whole work
    std::size_t bytes = 0;  //!< address space of the child (0: no limit)
};

//! \brief The work in the child did not give a result.
class IsolateError : public Error {
  public:
    enum class Kind { Failed, Timeout, OutOfMemory, Crashed };
    IsolateError(Kind kind, const std::string& what) : Error(what), kind_(kind) {}
    Kind kind() const { return kind_; }

  private:
    Kind kind_;
};

//! \brief Run `work` in a forked child under `limits` and return the bytes it returned.
//! An exception thrown by `work` comes back as IsolateError(Failed) with its message; a child
//! over its time is killed (Timeout), one that runs out of memory ends with OutOfMemory, one
//! that dies of a signal with Crashed (the signal named). The parent never blocks past the
//! time limit (plus the time to read what the child sent).
std::string run_isolated(const std::function<std::string()>& work, const IsolateLimits& limits);

//! \brief True in a sanitizer build (AddressSanitizer, ThreadSanitizer), whose shadow memory
//! needs more address space than a memory limit would leave.
bool sanitized_build();

//! \brief A binary writer and reader for what crosses the pipe: little-endian sizes and raw
//! arrays. The reader checks every count against the bytes left before it allocates.
class ByteWriter {
  public:
    void u64(unsigned long long v);
    void bytes(const void* p, std::size_t n);
    void str(const std::string& s) {
        u64(s.size());
        bytes(s.data(), s.size());
    }
    std::string take() { return std::move(out_); }

  private:
    std::string out_;
};

class ByteReader {
  public:
    explicit ByteReader(const std::string& in) : in_(in) {}
    unsigned long long u64();
    //! \brief `count` items of `item_size` bytes into `dst` (resized); throws when fewer remain.
    template <class V>
    void array(V& dst, std::size_t count) {
        using T = typename V::value_type;
        need(count, sizeof(T));
        dst.resize(count);
        copy(dst.data(), count * sizeof(T));
    }
    std::string str();
    bool done() const { return at_ == in_.size(); }

  private:
    void need(unsigned long long count, std::size_t item_size) const;
    void copy(void* dst, std::size_t n);
    const std::string& in_;
    std::size_t at_ = 0;
};

}  // namespace depict
