// Flat binary records for the processed-scene and line caches: plain values and arrays as a
// count followed by their raw bytes (this machine's byte order; the caches are per machine).
// The reader never reads past the end: the first short read clears ok() and every later read
// fails too, so a caller may read a whole record and check once.
#pragma once

#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace sf {

class BinaryWriter {
 public:
  // Large records are written once into a buffer of their final size: growing one by doubling
  // touches every page several times, and page faults are what a 10 MB record costs.
  void reserve(std::size_t n) { buf_.reserve(n); }
  void raw(const void* p, std::size_t n) { buf_.append(static_cast<const char*>(p), n); }
  // Overwrites bytes already written (a header field known only after the payload).
  template <class T>
  void patch(std::size_t at, const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    std::memcpy(buf_.data() + at, &v, sizeof v);
  }
  std::size_t size() const { return buf_.size(); }
  std::string take() { return std::move(buf_); }
  template <class T>
  void pod(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    raw(&v, sizeof v);
  }
  template <class T>
  void vec(const std::vector<T>& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    pod(static_cast<std::uint64_t>(v.size()));
    if (!v.empty()) raw(v.data(), v.size() * sizeof(T));
  }
  void str(const std::string& s) {
    pod(static_cast<std::uint64_t>(s.size()));
    raw(s.data(), s.size());
  }
  const std::string& bytes() const { return buf_; }

 private:
  std::string buf_;
};

// The same interface as BinaryWriter, counting bytes only: a record's exact size before writing.
class ByteCounter {
 public:
  void raw(const void*, std::size_t n) { n_ += n; }
  template <class T>
  void pod(const T&) { n_ += sizeof(T); }
  template <class T>
  void vec(const std::vector<T>& v) { n_ += sizeof(std::uint64_t) + v.size() * sizeof(T); }
  void str(const std::string& s) { n_ += sizeof(std::uint64_t) + s.size(); }
  std::size_t size() const { return n_; }

 private:
  std::size_t n_ = 0;
};

class BinaryReader {
 public:
  explicit BinaryReader(std::string_view data) : data_(data) {}
  template <class T>
  bool pod(T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    if (!ok_ || data_.size() - at_ < sizeof v) return ok_ = false;
    std::memcpy(&v, data_.data() + at_, sizeof v);
    at_ += sizeof v;
    return true;
  }
  template <class T>
  bool vec(std::vector<T>& v) {
    std::uint64_t n = 0;
    if (!pod(n) || n > (data_.size() - at_) / sizeof(T)) return ok_ = false;
    v.resize(n);
    if (n) std::memcpy(v.data(), data_.data() + at_, n * sizeof(T));
    at_ += n * sizeof(T);
    return true;
  }
  bool str(std::string& s) {
    std::uint64_t n = 0;
    if (!pod(n) || n > data_.size() - at_) return ok_ = false;
    s.assign(data_.data() + at_, n);
    at_ += n;
    return true;
  }
  bool ok() const { return ok_; }
  bool atEnd() const { return at_ == data_.size(); }
  // Bytes not yet read: a count read from the record can be checked against it before any
  // allocation (n items of at least k bytes each need n <= remaining() / k).
  std::size_t remaining() const { return ok_ ? data_.size() - at_ : 0; }
  // Marks the record bad (a caller's own consistency check failed).
  void fail() { ok_ = false; }

 private:
  std::string_view data_;
  std::size_t at_ = 0;
  bool ok_ = true;
};

}  // namespace sf
