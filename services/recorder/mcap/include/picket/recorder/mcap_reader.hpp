// A small MCAP reader of our own (https://mcap.dev/spec), streaming: it walks the file from the start,
// decompresses each chunk (zstd or none), checks every CRC the file carries (chunks, data section,
// summary), checks each chunk's Message Index against the messages it points at and the Summary's Chunk
// Indexes and Statistics against what it read, and hands every message to a callback in file order.
// A file that ends early (a killed recorder, a full disk) is read up to its last complete record and
// reported as truncated; a file that is wrong (bad CRC, bad index, malformed record) throws McapError.
// Memory: one chunk at a time.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <span>
#include <string>
#include <vector>

#include "picket/recorder/mcap_format.hpp"

namespace picket::recorder {

struct McapSchema {
  std::uint16_t id{0};
  std::string name, encoding, data;
};

struct McapChannel {
  std::uint16_t id{0};
  std::uint16_t schema_id{0};
  std::string topic, message_encoding;
  std::map<std::string, std::string> metadata;
};

struct McapMessage {
  std::uint16_t channel_id{0};
  std::uint32_t sequence{0};
  std::uint64_t log_time{0};
  std::uint64_t publish_time{0};
  std::span<const std::uint8_t> data;  // valid during the callback only
};

struct McapStatistics {
  std::uint64_t message_count{0};
  std::uint16_t schema_count{0};
  std::uint32_t channel_count{0}, attachment_count{0}, metadata_count{0}, chunk_count{0};
  std::uint64_t message_start_time{0}, message_end_time{0};
  std::map<std::uint16_t, std::uint64_t> channel_message_counts;
};

// what a read found
struct McapReadResult {
  std::string profile, library;               // from the Header
  bool complete{false};                       // Data End, summary and Footer read, trailing magic there
  std::string truncation;                     // why not complete ("" when complete)
  std::uint64_t messages{0};                  // messages handed to the callback
  std::uint64_t chunks{0};                    // complete chunks read
  std::uint64_t bytes_read{0};                // up to the end of the last complete record
  bool data_crc_checked{false};               // the Data End carried a CRC and it matched
  bool summary_crc_checked{false};            // the Footer carried a CRC and it matched
  std::uint64_t chunk_crcs_checked{0};        // chunks whose CRC was present and matched
  std::uint64_t index_entries_checked{0};     // Message Index entries that pointed at their message
  bool has_statistics{false};
  McapStatistics statistics;                  // from the summary (when complete)
  std::map<std::uint16_t, McapSchema> schemas;
  std::map<std::uint16_t, McapChannel> channels;
  std::vector<std::map<std::string, std::string>> metadata;  // Metadata records' values, in file order
  std::vector<std::string> metadata_names;
};

using McapMessageHandler = std::function<void(const McapChannel&, const McapMessage&)>;

// Reads `path` whole; throws McapError when it is not MCAP or is corrupt (truncation is not an error).
McapReadResult read_mcap(const std::filesystem::path& path, const McapMessageHandler& on_message);

}  // namespace picket::recorder
