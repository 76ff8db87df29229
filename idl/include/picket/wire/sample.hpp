// conversions between C++ values and the generated C samples: strings and vectors borrowed into a
// sample about to be written, sequences of a received sample viewed as spans. Process code uses these
// (in its one conversion unit) instead of touching _buffer/_length/_release or casting const away.
#pragma once

#include <cstdint>
#include <limits>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace picket::wire {

// A string member pointing into `s`, for a sample that is only written (dds_write copies it out and
// never writes through it). `s` must outlive the write.
inline char* borrow(std::string& s) { return s.data(); }
inline char* borrow(const std::string& s) {
  // dds_write only reads the sample, so the pointer is never written through
  return const_cast<char*>(s.c_str());
}

// A bounded string member (IDL string<N>: a char[N+1] in the sample) set to `s`; throws
// std::length_error when `s` is longer than the bound (a sample over its bound cannot be written, and a
// reader would drop it: the loaders keep names within the bounds, so this is a programming error).
template <std::size_t N>
void assign(char (&dst)[N], std::string_view s) {
  static_assert(N > 0);
  if (s.size() > N - 1) {
    throw std::length_error("string of " + std::to_string(s.size()) + " characters is over its IDL bound of " +
                            std::to_string(N - 1) + ": '" + std::string(s.substr(0, 80)) + "'");
  }
  s.copy(dst, s.size());
  dst[s.size()] = '\0';
}

// A borrowed run of elements; converts to any generated sequence type of T (dds_sequence_...) with
// _release false, so Cyclone never frees it. The storage must outlive the write.
template <class T>
class BorrowedSeq {
 public:
  BorrowedSeq(const T* data, std::size_t size) : data_(const_cast<T*>(data)), size_(checked_size(size)) {}
  template <class Seq>
  operator Seq() const {  // NOLINT(google-explicit-constructor): the point is `sample.seq = borrow_seq(v)`
    static_assert(std::is_same_v<decltype(Seq{}._buffer), T*>, "the sequence holds another element type");
    Seq s{};
    s._maximum = size_;
    s._length = size_;
    s._buffer = size_ == 0 ? nullptr : data_;
    s._release = false;
    return s;
  }

 private:
  static std::uint32_t checked_size(std::size_t n) {
    if (n > std::numeric_limits<std::uint32_t>::max()) throw std::length_error("sequence longer than 2^32-1");
    return static_cast<std::uint32_t>(n);
  }
  T* data_;  // never written through: samples built from it are only written
  std::uint32_t size_;
};

// `sample.seq = borrow_seq(v)`: the sequence points into `v` (which must outlive the write).
template <class T>
BorrowedSeq<T> borrow_seq(const std::vector<T>& v) {
  return BorrowedSeq<T>(v.data(), v.size());
}
template <class T>
BorrowedSeq<T> borrow_seq(std::span<const T> v) {
  return BorrowedSeq<T>(v.data(), v.size());
}

// The elements of a received sequence (empty when it has none); valid while the sample is.
template <class Seq>
  requires requires(const Seq& s) {
    s._buffer;
    s._length;
  }
auto view(const Seq& seq) {
  using T = std::remove_pointer_t<decltype(seq._buffer)>;
  if (seq._buffer == nullptr) return std::span<const T>();
  return std::span<const T>(seq._buffer, seq._length);
}

// How many elements a received sequence says it holds (its _length), whether or not it has them: a
// size check refuses a sample whose count is over its bound, or that names elements it has no buffer
// for (length(seq) != view(seq).size()).
template <class Seq>
  requires requires(const Seq& s) {
    s._buffer;
    s._length;
  }
std::uint32_t length(const Seq& seq) {
  return seq._length;
}

// A received string member ("" for a null pointer); valid while the sample is.
inline std::string_view view(const char* s) { return s == nullptr ? std::string_view() : std::string_view(s); }

}  // namespace picket::wire
