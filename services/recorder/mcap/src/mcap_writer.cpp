#include "picket/recorder/mcap_writer.hpp"

#include <fcntl.h>
#include <unistd.h>
#include <zstd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "picket/recorder/crc32.hpp"

namespace picket::recorder {
namespace {

ZSTD_CCtx* cctx(void* p) { return static_cast<ZSTD_CCtx*>(p); }

}  // namespace

McapWriter::McapWriter(const std::filesystem::path& path, McapWriterOptions options)
    : path_(path), options_(std::move(options)) {
  if (options_.chunk_size == 0) throw McapError("mcap: chunk size 0");
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) throw McapError("mcap: cannot create " + path.string() + ": " + std::strerror(errno));
  if (options_.compress) {
    zstd_ = ZSTD_createCCtx();
    if (zstd_ == nullptr) throw McapError("mcap: zstd could not make a compression context");
    ZSTD_CCtx_setParameter(cctx(zstd_), ZSTD_c_compressionLevel, options_.zstd_level);
  }
  std::vector<std::uint8_t> out;
  ByteWriter w(out);
  w.raw(kMcapMagic);
  const std::size_t h = w.begin_record(Op::kHeader);
  w.string(options_.profile);
  w.string(options_.library);
  w.end_record(h);
  write_out(out);
  chunk_.reserve(options_.chunk_size + (options_.chunk_size >> 3));
}

McapWriter::~McapWriter() {
  try {
    close();
  } catch (...) {
    // the destructor cannot report; close() did what it could and the fd is closed below
  }
  if (fd_ >= 0) ::close(fd_);
  if (zstd_ != nullptr) ZSTD_freeCCtx(cctx(zstd_));
}

void McapWriter::write_out(std::span<const std::uint8_t> bytes) {
  if (fd_ < 0) throw McapError("mcap: " + path_.string() + " is closed");
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int err = n < 0 ? errno : ENOSPC;
      // a partial record may be on disk now: readers stop before it (it is the file's truncated tail).
      // The writer is done: nothing more is appended after a torn record.
      ::close(fd_);
      fd_ = -1;
      throw McapError("mcap: writing " + path_.string() + " failed at byte " + std::to_string(offset_ + done) + ": " +
                      std::strerror(err));
    }
    done += static_cast<std::size_t>(n);
  }
  data_crc_ = crc32_update(data_crc_, bytes);
  offset_ += bytes.size();
  stats_.file_bytes = offset_;
}

void McapWriter::append_schema_record(std::vector<std::uint8_t>& out, std::uint16_t id) const {
  const Schema& s = schemas_.at(id - 1U);
  ByteWriter w(out);
  const std::size_t r = w.begin_record(Op::kSchema);
  w.u16(id);
  w.string(s.name);
  w.string(s.encoding);
  w.u32(ByteWriter::checked32(s.data.size()));
  w.raw(s.data);
  w.end_record(r);
}

void McapWriter::append_channel_record(std::vector<std::uint8_t>& out, std::uint16_t id) const {
  const Channel& c = channels_.at(id - 1U);
  ByteWriter w(out);
  const std::size_t r = w.begin_record(Op::kChannel);
  w.u16(id);
  w.u16(c.schema_id);
  w.string(c.topic);
  w.string(c.message_encoding);
  w.map(c.metadata);
  w.end_record(r);
}

std::uint16_t McapWriter::add_schema(const std::string& name, const std::string& encoding, const std::string& data) {
  if (schemas_.size() >= 0xFFFF) throw McapError("mcap: more than 65535 schemas");
  schemas_.push_back({name, encoding, data});
  const auto id = static_cast<std::uint16_t>(schemas_.size());
  // into the open chunk: a reader of a truncated file finds it before the first message that needs it
  append_schema_record(chunk_, id);
  return id;
}

std::uint16_t McapWriter::add_channel(std::uint16_t schema_id, const std::string& topic,
                                      const std::string& message_encoding,
                                      const std::map<std::string, std::string>& metadata) {
  if (schema_id > schemas_.size()) throw McapError("mcap: channel '" + topic + "' names unknown schema " + std::to_string(schema_id));
  if (channels_.size() >= 0xFFFF) throw McapError("mcap: more than 65535 channels");
  channels_.push_back({schema_id, topic, message_encoding, metadata});
  const auto id = static_cast<std::uint16_t>(channels_.size());
  append_channel_record(chunk_, id);
  return id;
}

void McapWriter::write(std::uint16_t channel_id, std::uint32_t sequence, std::uint64_t log_time_ns,
                       std::uint64_t publish_time_ns, std::span<const std::uint8_t> data) {
  if (fd_ < 0) throw McapError("mcap: " + path_.string() + " is closed");
  if (channel_id == 0 || channel_id > channels_.size()) throw McapError("mcap: unknown channel " + std::to_string(channel_id));
  chunk_index_[channel_id].emplace_back(log_time_ns, chunk_.size());
  ByteWriter w(chunk_);
  const std::size_t r = w.begin_record(Op::kMessage);
  w.u16(channel_id);
  w.u32(sequence);
  w.u64(log_time_ns);
  w.u64(publish_time_ns);
  w.raw(data);
  w.end_record(r);
  if (!chunk_has_messages_) {
    chunk_start_ = chunk_end_ = log_time_ns;
    chunk_has_messages_ = true;
  }
  chunk_start_ = std::min(chunk_start_, log_time_ns);
  chunk_end_ = std::max(chunk_end_, log_time_ns);
  if (stats_.messages == 0) first_time_ = last_time_ = log_time_ns;
  first_time_ = std::min(first_time_, log_time_ns);
  last_time_ = std::max(last_time_, log_time_ns);
  stats_.first_log_time = first_time_;
  stats_.last_log_time = last_time_;
  ++stats_.messages;
  ++channel_counts_[channel_id];
  stats_.bytes_in += data.size();
  if (chunk_.size() >= options_.chunk_size) flush();
}

void McapWriter::flush() {
  if (fd_ < 0 || chunk_.empty()) return;
  const std::uint32_t crc = crc32(chunk_);
  std::span<const std::uint8_t> records = chunk_;
  if (options_.compress) {
    compressed_.resize(ZSTD_compressBound(chunk_.size()));
    const std::size_t n = ZSTD_compress2(cctx(zstd_), compressed_.data(), compressed_.size(), chunk_.data(), chunk_.size());
    if (ZSTD_isError(n)) throw McapError(std::string("mcap: zstd: ") + ZSTD_getErrorName(n));
    records = std::span<const std::uint8_t>(compressed_.data(), n);
  }
  const std::string compression = options_.compress ? "zstd" : "";
  std::vector<std::uint8_t> out;
  out.reserve(records.size() + 256 + chunk_index_.size() * 64);
  ByteWriter w(out);
  const std::size_t r = w.begin_record(Op::kChunk);
  w.u64(chunk_has_messages_ ? chunk_start_ : 0);
  w.u64(chunk_has_messages_ ? chunk_end_ : 0);
  w.u64(chunk_.size());
  w.u32(crc);
  w.string(compression);
  w.u64(records.size());
  w.raw(records);
  w.end_record(r);
  ChunkIndexEntry e{};
  e.start_time = chunk_has_messages_ ? chunk_start_ : 0;
  e.end_time = chunk_has_messages_ ? chunk_end_ : 0;
  e.offset = offset_;
  e.length = out.size();
  e.compressed_size = records.size();
  e.uncompressed_size = chunk_.size();
  for (const auto& [channel, entries] : chunk_index_) {
    e.index_offsets[channel] = offset_ + out.size();
    const std::size_t m = w.begin_record(Op::kMessageIndex);
    w.u16(channel);
    w.u32(ByteWriter::checked32(entries.size() * 16));
    for (const auto& [t, off] : entries) {
      w.u64(t);
      w.u64(off);
    }
    w.end_record(m);
  }
  e.index_length = out.size() - e.length;
  write_out(out);  // one write: the chunk and its indexes reach the file together
  chunk_indexes_.push_back(std::move(e));
  ++stats_.chunks;
  chunk_.clear();
  chunk_index_.clear();
  chunk_has_messages_ = false;
}

void McapWriter::add_metadata(const std::string& name, const std::map<std::string, std::string>& values) {
  std::vector<std::uint8_t> out;
  ByteWriter w(out);
  const std::size_t r = w.begin_record(Op::kMetadata);
  w.string(name);
  w.map(values);
  w.end_record(r);
  const std::uint64_t at = offset_;
  write_out(out);
  metadata_indexes_.push_back({at, out.size(), name});
}

void McapWriter::close() {
  if (fd_ < 0) return;
  flush();
  std::vector<std::uint8_t> out;
  ByteWriter w(out);
  // Data End: the CRC of every byte before it, from the leading magic on
  const std::size_t de = w.begin_record(Op::kDataEnd);
  w.u32(data_crc_);
  w.end_record(de);
  const std::uint64_t summary_start = offset_ + out.size();
  const std::size_t summary_at = out.size();
  struct Group {
    Op op;
    std::uint64_t start, length;
  };
  std::vector<Group> groups;
  auto group = [&](Op op, auto&& body) {
    const std::size_t before = out.size();
    body();
    if (out.size() > before) groups.push_back({op, offset_ + before, out.size() - before});
  };
  group(Op::kSchema, [&] {
    for (std::size_t i = 0; i < schemas_.size(); ++i) append_schema_record(out, static_cast<std::uint16_t>(i + 1));
  });
  group(Op::kChannel, [&] {
    for (std::size_t i = 0; i < channels_.size(); ++i) append_channel_record(out, static_cast<std::uint16_t>(i + 1));
  });
  group(Op::kStatistics, [&] {
    const std::size_t s = w.begin_record(Op::kStatistics);
    w.u64(stats_.messages);
    w.u16(static_cast<std::uint16_t>(schemas_.size()));
    w.u32(static_cast<std::uint32_t>(channels_.size()));
    w.u32(0);  // attachments
    w.u32(static_cast<std::uint32_t>(metadata_indexes_.size()));
    w.u32(static_cast<std::uint32_t>(chunk_indexes_.size()));
    w.u64(stats_.messages > 0 ? first_time_ : 0);
    w.u64(stats_.messages > 0 ? last_time_ : 0);
    w.u32(ByteWriter::checked32(channel_counts_.size() * 10));
    for (const auto& [id, n] : channel_counts_) {
      w.u16(id);
      w.u64(n);
    }
    w.end_record(s);
  });
  group(Op::kChunkIndex, [&] {
    for (const ChunkIndexEntry& e : chunk_indexes_) {
      const std::size_t c = w.begin_record(Op::kChunkIndex);
      w.u64(e.start_time);
      w.u64(e.end_time);
      w.u64(e.offset);
      w.u64(e.length);
      w.u32(ByteWriter::checked32(e.index_offsets.size() * 10));
      for (const auto& [id, off] : e.index_offsets) {
        w.u16(id);
        w.u64(off);
      }
      w.u64(e.index_length);
      w.string(options_.compress ? "zstd" : "");
      w.u64(e.compressed_size);
      w.u64(e.uncompressed_size);
      w.end_record(c);
    }
  });
  group(Op::kMetadataIndex, [&] {
    for (const MetadataIndexEntry& m : metadata_indexes_) {
      const std::size_t c = w.begin_record(Op::kMetadataIndex);
      w.u64(m.offset);
      w.u64(m.length);
      w.string(m.name);
      w.end_record(c);
    }
  });
  const std::uint64_t summary_offset_start = offset_ + out.size();
  for (const Group& g : groups) {
    const std::size_t so = w.begin_record(Op::kSummaryOffset);
    w.u8(static_cast<std::uint8_t>(g.op));
    w.u64(g.start);
    w.u64(g.length);
    w.end_record(so);
  }
  // the Footer's length is fixed (20): written up front, since the CRC below covers it
  w.u8(static_cast<std::uint8_t>(Op::kFooter));
  w.u64(20);
  w.u64(summary_start);
  w.u64(summary_offset_start);
  // the summary CRC covers the summary, the summary offsets and the footer up to this field
  const std::uint32_t summary_crc =
      crc32(std::span<const std::uint8_t>(out.data() + summary_at, out.size() - summary_at));
  w.u32(summary_crc);
  w.raw(kMcapMagic);
  write_out(out);
  if (::fsync(fd_) != 0 && errno != EINVAL) {
    const int err = errno;
    ::close(fd_);
    fd_ = -1;
    throw McapError("mcap: fsync " + path_.string() + ": " + std::strerror(err));
  }
  if (::close(fd_) != 0) {
    fd_ = -1;
    throw McapError("mcap: closing " + path_.string() + ": " + std::strerror(errno));
  }
  fd_ = -1;
}

}  // namespace picket::recorder
