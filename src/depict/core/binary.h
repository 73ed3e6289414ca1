#pragma once
//! \file Bytes for small versioned files (render state checkpoints): a writer of plain values,
//! a reader that refuses a truncated or oversized file with an InputError naming it, and the
//! FNV-1a hash that fingerprints what such a file was made from.

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "depict/core/error.h"

namespace depict {

//! \brief FNV-1a, 64 bits: fast, stable across platforms and runs (not cryptographic).
class Fnv1a {
  public:
    void add(const void* data, std::size_t n) {
        const auto* p = static_cast<const unsigned char*>(data);
        for (std::size_t i = 0; i < n; ++i) h_ = (h_ ^ p[i]) * 0x100000001b3ull;
    }
    template <class T>
    void add(const T& v) {
        static_assert(std::is_trivially_copyable_v<T>);
        add(&v, sizeof v);
    }
    template <class T>
    void add_all(const std::vector<T>& v) {
        static_assert(std::is_trivially_copyable_v<T>);
        add(v.size());
        if (!v.empty()) add(v.data(), v.size() * sizeof(T));
    }
    void add(std::string_view s) {
        add(s.size());
        add(s.data(), s.size());
    }
    std::uint64_t value() const { return h_; }

  private:
    std::uint64_t h_ = 0xcbf29ce484222325ull;
};

//! \brief Plain values appended in the machine's byte order (little-endian on every platform

//! \brief Append the FNV-1a hash of `bytes` to them (8 bytes): a file's checksum.
inline void append_checksum(std::string& bytes) {
    Fnv1a h;
    h.add(bytes.data(), bytes.size());
    const std::uint64_t sum = h.value();
    bytes.append(reinterpret_cast<const char*>(&sum), sizeof sum);
}
//! \brief Whether the last 8 bytes of `bytes` are the FNV-1a hash of those before them.
inline bool checksum_matches(std::string_view bytes) {
    if (bytes.size() < 8) return false;
    std::uint64_t sum = 0;
    std::memcpy(&sum, bytes.data() + bytes.size() - 8, 8);
    Fnv1a h;
    h.add(bytes.data(), bytes.size() - 8);
    return h.value() == sum;
}

//! depict builds for).
class ByteWriter {
  public:
    template <class T>
    void put(const T& v) {
        static_assert(std::is_trivially_copyable_v<T>);
        bytes_.append(reinterpret_cast<const char*>(&v), sizeof v);
    }
    template <class T>
    void put_all(const std::vector<T>& v) {
        put<std::uint64_t>(v.size());
        if (!v.empty())
            bytes_.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
    }
    void put(std::string_view s) {
        put<std::uint64_t>(s.size());
        bytes_.append(s.data(), s.size());
    }
    const std::string& bytes() const { return bytes_; }

  private:
    std::string bytes_;
};

//! \brief Reads what a ByteWriter wrote. \throw InputError (file, "truncated") past the end,
//! or for a count larger than what is left.
class ByteReader {
  public:
    ByteReader(std::string_view data, std::string file) : data_(data), file_(std::move(file)) {}
    template <class T>
    T get() {
        static_assert(std::is_trivially_copyable_v<T>);
        need(sizeof(T));
        T v;
        std::memcpy(&v, data_.data() + at_, sizeof v);
        at_ += sizeof v;
        return v;
    }
    template <class T>
    std::vector<T> get_all() {
        std::vector<T> v(get_count(sizeof(T)));
        if (!v.empty()) std::memcpy(v.data(), data_.data() + at_, v.size() * sizeof(T));
        at_ += v.size() * sizeof(T);
        return v;
    }
    std::string get_string() {
        const auto v = get_all<char>();
        return std::string(v.begin(), v.end());
    }
    //! \brief A count of items of at least `item_bytes` each, checked against what is left.
    std::size_t get_count(std::size_t item_bytes) {
        const auto n = get<std::uint64_t>();
        if (n > (data_.size() - at_) / std::max<std::size_t>(1, item_bytes))
            fail("a count larger than the file");
        return static_cast<std::size_t>(n);
    }
    bool done() const { return at_ == data_.size(); }
    std::size_t offset() const { return at_; }
    [[noreturn]] void fail(const std::string& why) const {
        throw InputError(file_, 0, why + " (at byte " + std::to_string(at_) + ")");
    }

  private:
    void need(std::size_t n) const {
        if (data_.size() - at_ < n) fail("truncated");
    }
    std::string_view data_;
    std::string file_;
    std::size_t at_ = 0;
};

}  // namespace depict
