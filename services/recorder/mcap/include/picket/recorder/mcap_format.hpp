// The MCAP container format (https://mcap.dev/spec, major version 0): opcodes, the magic, and the
// little-endian primitives (uint16/32/64, String, Bytes, Map, Array) records are built from. Shared by
// our writer and our reader; pure, no I/O.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace picket::recorder {

// a malformed, truncated or unwritable MCAP file, with what and where
class McapError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

inline constexpr std::array<std::uint8_t, 8> kMcapMagic = {0x89, 'M', 'C', 'A', 'P', 0x30, '\r', '\n'};

enum class Op : std::uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kMessageIndex = 0x07,
  kChunkIndex = 0x08,
  kAttachment = 0x09,
  kAttachmentIndex = 0x0A,
  kStatistics = 0x0B,
  kMetadata = 0x0C,
  kMetadataIndex = 0x0D,
  kSummaryOffset = 0x0E,
  kDataEnd = 0x0F,
};
// opcode (1) + content length (8)
inline constexpr std::size_t kRecordPrefix = 9;

// appends little-endian MCAP primitives to a byte vector
class ByteWriter {
 public:
  explicit ByteWriter(std::vector<std::uint8_t>& out) : out_(out) {}
  void u8(std::uint8_t v) { out_.push_back(v); }
  void u16(std::uint16_t v) { le(v, 2); }
  void u32(std::uint32_t v) { le(v, 4); }
  void u64(std::uint64_t v) { le(v, 8); }
  void raw(std::span<const std::uint8_t> b) { out_.insert(out_.end(), b.begin(), b.end()); }
  void raw(std::string_view s) { out_.insert(out_.end(), s.begin(), s.end()); }
  void string(std::string_view s) {
    u32(checked32(s.size()));
    raw(s);
  }
  void map(const std::map<std::string, std::string>& m) {
    std::size_t n = 0;
    for (const auto& [k, v] : m) n += 8 + k.size() + v.size();
    u32(checked32(n));
    for (const auto& [k, v] : m) {
      string(k);
      string(v);
    }
  }
  // Starts a record: writes the opcode and a length placeholder; returns where the content begins.
  std::size_t begin_record(Op op) {
    u8(static_cast<std::uint8_t>(op));
    u64(0);
    return out_.size();
  }
  // Fills in the content length of the record begun at `content_start`.
  void end_record(std::size_t content_start) {
    const std::uint64_t len = out_.size() - content_start;
    for (int i = 0; i < 8; ++i) out_[content_start - 8 + static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(len >> (8 * i));
  }
  std::size_t size() const { return out_.size(); }
  static std::uint32_t checked32(std::size_t n) {
    if (n > 0xFFFFFFFFULL) throw McapError("mcap: a field longer than 4 GiB");
    return static_cast<std::uint32_t>(n);
  }

 private:
  void le(std::uint64_t v, int bytes) {
    for (int i = 0; i < bytes; ++i) out_.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  std::vector<std::uint8_t>& out_;
};

// reads little-endian MCAP primitives from a record's content; throws McapError past its end
class ByteReader {
 public:
  ByteReader(std::span<const std::uint8_t> data, std::string_view what) : data_(data), what_(what) {}
  std::uint8_t u8() { return static_cast<std::uint8_t>(le(1)); }
  std::uint16_t u16() { return static_cast<std::uint16_t>(le(2)); }
  std::uint32_t u32() { return static_cast<std::uint32_t>(le(4)); }
  std::uint64_t u64() { return le(8); }
  std::span<const std::uint8_t> bytes(std::uint64_t n) {
    need(n);
    auto s = data_.subspan(pos_, static_cast<std::size_t>(n));
    pos_ += static_cast<std::size_t>(n);
    return s;
  }
  std::string string() {
    const auto b = bytes(u32());
    return std::string(b.begin(), b.end());
  }
  std::map<std::string, std::string> string_map() {
    ByteReader inner(bytes(u32()), what_);
    std::map<std::string, std::string> m;
    while (!inner.done()) {
      std::string k = inner.string();
      m[std::move(k)] = inner.string();
    }
    return m;
  }
  std::span<const std::uint8_t> rest() { return bytes(data_.size() - pos_); }
  bool done() const { return pos_ == data_.size(); }
  std::size_t pos() const { return pos_; }

 private:
  void need(std::uint64_t n) const {
    if (n > data_.size() - pos_) {
      throw McapError("mcap: " + std::string(what_) + " record is shorter than its fields (needs " + std::to_string(n) +
                      " bytes at " + std::to_string(pos_) + " of " + std::to_string(data_.size()) + ")");
    }
  }
  std::uint64_t le(int n) {
    need(static_cast<std::uint64_t>(n));
    std::uint64_t v = 0;
    for (int i = 0; i < n; ++i) v |= static_cast<std::uint64_t>(data_[pos_ + static_cast<std::size_t>(i)]) << (8 * i);
    pos_ += static_cast<std::size_t>(n);
    return v;
  }
  std::span<const std::uint8_t> data_;
  std::string_view what_;
  std::size_t pos_{0};
};

}  // namespace picket::recorder
