// An MCAP writer written from the specification (https://mcap.dev/spec): Header, Schema, Channel,
// Message records in zstd-compressed Chunks, each followed by its Message Index records; at close the
// Data End (CRC of the data section), the Summary (Schemas, Channels, Statistics, Chunk and Metadata
// Indexes), Summary Offsets and the Footer (CRC of the summary).
//
// Durability: every chunk goes to the file in one write() the moment it is full (no stdio buffer), so a
// killed process or a full disk leaves a file readable up to its last complete chunk; what is lost is
// the open chunk (at most `chunk_size` bytes of messages) and the summary. Memory is bounded by one
// chunk (uncompressed and compressed) plus one Chunk Index entry per chunk written.
// Pure file I/O: no DDS, no clock.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <span>
#include <string>
#include <vector>

#include "picket/recorder/mcap_format.hpp"

namespace picket::recorder {

struct McapWriterOptions {
  std::size_t chunk_size{4 << 20};  // a chunk is closed once its uncompressed records reach this many bytes
  bool compress{true};              // zstd the chunks ("" compression otherwise)
  int zstd_level{3};                // zstd's default: fast, already ~x10 on rendered frames
  std::string profile;              // the Header's profile ("" = none of the well-known ones)
  std::string library{"picket mcap writer"};
};

// what the writer has put in the file so far
struct McapWriterStats {
  std::uint64_t messages{0};
  std::uint64_t chunks{0};
  std::uint64_t bytes_in{0};       // message payload bytes given to write()
  std::uint64_t file_bytes{0};     // bytes written to the file
  std::uint64_t first_log_time{0};  // earliest and latest message log time (0 before any message)
  std::uint64_t last_log_time{0};
};

class McapWriter {
 public:
  // Creates (truncates) `path` and writes the magic and Header; throws McapError when it cannot.
  McapWriter(const std::filesystem::path& path, McapWriterOptions options = {});
  // Closes the file if close() was not called (errors are swallowed: call close() to see them).
  ~McapWriter();
  McapWriter(const McapWriter&) = delete;
  McapWriter& operator=(const McapWriter&) = delete;

  // Registers a schema (`encoding` e.g. "omgidl", `data` its text); returns its id (from 1).
  std::uint16_t add_schema(const std::string& name, const std::string& encoding, const std::string& data);
  // Registers a channel on `topic` (schema 0: none); returns its id (from 1).
  std::uint16_t add_channel(std::uint16_t schema_id, const std::string& topic, const std::string& message_encoding,
                            const std::map<std::string, std::string>& metadata = {});
  // Appends one message; closes the chunk when it is full. Throws McapError on a write error (the file
  // keeps every chunk written before).
  void write(std::uint16_t channel_id, std::uint32_t sequence, std::uint64_t log_time_ns, std::uint64_t publish_time_ns,
             std::span<const std::uint8_t> data);
  // A Metadata record (name, key/value pairs), outside the chunks, indexed in the summary.
  void add_metadata(const std::string& name, const std::map<std::string, std::string>& values);
  // Writes the open chunk now (a recorder's periodic flush bounds what a kill can lose).
  void flush();
  // Writes the open chunk, the Data End, the summary and the Footer, and closes the file. Idempotent.
  void close();

  bool closed() const { return fd_ < 0; }
  const McapWriterStats& stats() const { return stats_; }
  // uncompressed bytes in the open chunk
  std::size_t open_chunk_bytes() const { return chunk_.size(); }

 private:
  struct ChunkIndexEntry {
    std::uint64_t start_time, end_time, offset, length, index_length, compressed_size, uncompressed_size;
    std::map<std::uint16_t, std::uint64_t> index_offsets;
  };
  struct MetadataIndexEntry {
    std::uint64_t offset, length;
    std::string name;
  };
  void write_out(std::span<const std::uint8_t> bytes);
  void append_schema_record(std::vector<std::uint8_t>& out, std::uint16_t id) const;
  void append_channel_record(std::vector<std::uint8_t>& out, std::uint16_t id) const;

  std::filesystem::path path_;
  McapWriterOptions options_;
  int fd_{-1};
  void* zstd_{nullptr};            // ZSTD_CCtx, reused across chunks
  std::uint64_t offset_{0};        // bytes written to the file
  std::uint32_t data_crc_{0};      // CRC of everything written so far (the data section until Data End)
  McapWriterStats stats_;

  struct Schema {
    std::string name, encoding, data;
  };
  struct Channel {
    std::uint16_t schema_id;
    std::string topic, message_encoding;
    std::map<std::string, std::string> metadata;
  };
  std::vector<Schema> schemas_;    // id = index + 1
  std::vector<Channel> channels_;  // id = index + 1
  std::map<std::uint16_t, std::uint64_t> channel_counts_;
  std::uint64_t first_time_{0}, last_time_{0};

  // the open chunk
  std::vector<std::uint8_t> chunk_;
  std::vector<std::uint8_t> compressed_;
  std::map<std::uint16_t, std::vector<std::pair<std::uint64_t, std::uint64_t>>> chunk_index_;
  std::uint64_t chunk_start_{0}, chunk_end_{0};
  bool chunk_has_messages_{false};

  std::vector<ChunkIndexEntry> chunk_indexes_;
  std::vector<MetadataIndexEntry> metadata_indexes_;
};

}  // namespace picket::recorder
