#include "picket/recorder/mcap_reader.hpp"

#include <zstd.h>

#include <cstdio>
#include <cstring>
#include <memory>
#include <set>

#include "picket/recorder/crc32.hpp"

namespace picket::recorder {
namespace {

// larger records than this are refused as malformed (our chunks are megabytes)
constexpr std::uint64_t kMaxRecord = 1ULL << 32;

std::string op_name(std::uint8_t op) {
  switch (static_cast<Op>(op)) {
    case Op::kHeader: return "Header";
    case Op::kFooter: return "Footer";
    case Op::kSchema: return "Schema";
    case Op::kChannel: return "Channel";
    case Op::kMessage: return "Message";
    case Op::kChunk: return "Chunk";
    case Op::kMessageIndex: return "Message Index";
    case Op::kChunkIndex: return "Chunk Index";
    case Op::kAttachment: return "Attachment";
    case Op::kAttachmentIndex: return "Attachment Index";
    case Op::kStatistics: return "Statistics";
    case Op::kMetadata: return "Metadata";
    case Op::kMetadataIndex: return "Metadata Index";
    case Op::kSummaryOffset: return "Summary Offset";
    case Op::kDataEnd: return "Data End";
  }
  return "opcode " + std::to_string(op);
}

struct File {
  explicit File(const std::filesystem::path& p) : f(std::fopen(p.c_str(), "rb")) {}
  ~File() {
    if (f != nullptr) std::fclose(f);
  }
  File(const File&) = delete;
  File& operator=(const File&) = delete;
  // Reads up to n bytes; how many came.
  std::size_t read(std::uint8_t* out, std::size_t n) { return std::fread(out, 1, n, f); }
  std::FILE* f;
};

McapSchema parse_schema(std::span<const std::uint8_t> c) {
  ByteReader r(c, "Schema");
  McapSchema s;
  s.id = r.u16();
  s.name = r.string();
  s.encoding = r.string();
  const auto data = r.bytes(r.u32());
  s.data.assign(data.begin(), data.end());
  if (s.id == 0) throw McapError("mcap: a Schema record with id 0");
  return s;
}

McapChannel parse_channel(std::span<const std::uint8_t> c) {
  ByteReader r(c, "Channel");
  McapChannel ch;
  ch.id = r.u16();
  ch.schema_id = r.u16();
  ch.topic = r.string();
  ch.message_encoding = r.string();
  ch.metadata = r.string_map();
  return ch;
}

bool same(const McapSchema& a, const McapSchema& b) {
  return a.name == b.name && a.encoding == b.encoding && a.data == b.data;
}
bool same(const McapChannel& a, const McapChannel& b) {
  return a.schema_id == b.schema_id && a.topic == b.topic && a.message_encoding == b.message_encoding &&
         a.metadata == b.metadata;
}

class Walker {
 public:
  Walker(McapReadResult& res, const McapMessageHandler& cb) : res_(res), cb_(cb) {}

  void schema(const McapSchema& s) {
    auto [it, fresh] = res_.schemas.emplace(s.id, s);
    if (!fresh && !same(it->second, s)) throw McapError("mcap: two different Schema records share id " + std::to_string(s.id));
  }
  void channel(const McapChannel& ch) {
    if (ch.schema_id != 0 && !res_.schemas.contains(ch.schema_id)) {
      throw McapError("mcap: channel " + std::to_string(ch.id) + " ('" + ch.topic + "') names schema " +
                      std::to_string(ch.schema_id) + " before any Schema record with that id");
    }
    auto [it, fresh] = res_.channels.emplace(ch.id, ch);
    if (!fresh && !same(it->second, ch)) throw McapError("mcap: two different Channel records share id " + std::to_string(ch.id));
  }
  // one Message record's content; `where` for errors
  std::pair<std::uint16_t, std::uint64_t> message(std::span<const std::uint8_t> c) {
    ByteReader r(c, "Message");
    McapMessage m;
    m.channel_id = r.u16();
    m.sequence = r.u32();
    m.log_time = r.u64();
    m.publish_time = r.u64();
    m.data = r.rest();
    const auto it = res_.channels.find(m.channel_id);
    if (it == res_.channels.end()) throw McapError("mcap: a message on channel " + std::to_string(m.channel_id) + " before its Channel record");
    ++res_.messages;
    if (cb_) cb_(it->second, m);
    return {m.channel_id, m.log_time};
  }

  McapReadResult& res_;
  const McapMessageHandler& cb_;
};

}  // namespace

McapReadResult read_mcap(const std::filesystem::path& path, const McapMessageHandler& on_message) {
  McapReadResult res;
  File file(path);
  if (file.f == nullptr) throw McapError("mcap: cannot open " + path.string() + ": " + std::strerror(errno));
  std::error_code ec;
  const std::uint64_t file_size = std::filesystem::file_size(path, ec);
  if (ec) throw McapError("mcap: " + path.string() + ": " + ec.message());
  std::array<std::uint8_t, 8> magic{};
  if (file.read(magic.data(), magic.size()) != magic.size() || magic != kMcapMagic) {
    throw McapError("mcap: " + path.string() + " does not begin with the MCAP magic (not an MCAP v0 file)");
  }
  Walker walk(res, on_message);
  std::uint32_t data_crc = crc32(magic);
  std::uint64_t offset = magic.size();
  res.bytes_read = offset;
  bool in_summary = false;
  bool header_seen = false;
  std::uint64_t summary_start = 0;
  std::uint32_t summary_crc = 0;

  // what the data section held, for the summary's indexes to be checked against
  struct ChunkSeen {
    std::uint64_t length;
    std::map<std::uint16_t, std::uint64_t> index_offsets;
    std::uint64_t index_length{0};
  };
  std::map<std::uint64_t, ChunkSeen> chunks_seen;
  std::map<std::uint64_t, std::pair<std::uint16_t, std::uint64_t>> chunk_messages;  // offset -> channel, log time
  std::uint64_t last_chunk_offset = 0;
  std::set<std::uint64_t> metadata_seen;
  std::vector<std::uint8_t> content, records;
  std::unique_ptr<ZSTD_DCtx, decltype(&ZSTD_freeDCtx)> dctx(ZSTD_createDCtx(), &ZSTD_freeDCtx);

  for (;;) {
    std::array<std::uint8_t, kRecordPrefix> prefix{};
    const std::size_t got = file.read(prefix.data(), prefix.size());
    if (got == 0) {
      res.truncation = "the file ends after " + std::to_string(offset) + " bytes, before its " +
                       (in_summary ? std::string("Footer") : std::string("Data End record"));
      return res;
    }
    if (got < prefix.size()) {
      res.truncation = "the file ends inside a record header at byte " + std::to_string(offset);
      return res;
    }
    const std::uint8_t op = prefix[0];
    std::uint64_t len = 0;
    for (int i = 0; i < 8; ++i) len |= static_cast<std::uint64_t>(prefix[1 + static_cast<std::size_t>(i)]) << (8 * i);
    if (offset + kRecordPrefix + len > file_size) {
      res.truncation = "the last record (" + op_name(op) + " at byte " + std::to_string(offset) + ", " +
                       std::to_string(len) + " bytes) is cut off at byte " + std::to_string(file_size);
      return res;
    }
    if (len > kMaxRecord) throw McapError("mcap: a " + op_name(op) + " record of " + std::to_string(len) + " bytes at byte " + std::to_string(offset));
    content.resize(static_cast<std::size_t>(len));
    if (file.read(content.data(), content.size()) != content.size()) {
      res.truncation = "read error in the record at byte " + std::to_string(offset);
      return res;
    }
    const std::uint64_t at = offset;
    offset += kRecordPrefix + len;
    if (!header_seen) {
      if (op != static_cast<std::uint8_t>(Op::kHeader)) throw McapError("mcap: the first record is " + op_name(op) + ", not a Header");
      ByteReader r(content, "Header");
      res.profile = r.string();
      res.library = r.string();
      header_seen = true;
      data_crc = crc32_update(crc32_update(data_crc, prefix), content);
      res.bytes_read = offset;
      continue;
    }
    if (!in_summary && op != static_cast<std::uint8_t>(Op::kDataEnd)) {
      data_crc = crc32_update(crc32_update(data_crc, prefix), content);
    }
    if (in_summary && op != static_cast<std::uint8_t>(Op::kFooter)) {
      summary_crc = crc32_update(crc32_update(summary_crc, prefix), content);
    }
    switch (static_cast<Op>(op)) {
      case Op::kSchema: {
        const McapSchema s = parse_schema(content);
        if (in_summary) {
          const auto it = res.schemas.find(s.id);
          if (it == res.schemas.end() || !same(it->second, s)) throw McapError("mcap: the summary's Schema " + std::to_string(s.id) + " differs from the data section's");
        } else {
          walk.schema(s);
        }
        break;
      }
      case Op::kChannel: {
        const McapChannel ch = parse_channel(content);
        if (in_summary) {
          const auto it = res.channels.find(ch.id);
          if (it == res.channels.end() || !same(it->second, ch)) throw McapError("mcap: the summary's Channel " + std::to_string(ch.id) + " differs from the data section's");
        } else {
          walk.channel(ch);
        }
        break;
      }
      case Op::kMessage:
        if (in_summary) throw McapError("mcap: a Message record in the summary section");
        (void)walk.message(content);
        break;
      case Op::kChunk: {
        if (in_summary) throw McapError("mcap: a Chunk record in the summary section");
        ByteReader r(content, "Chunk");
        (void)r.u64();  // message start and end time: checked by the Chunk Index
        (void)r.u64();
        const std::uint64_t usize = r.u64();
        const std::uint32_t ucrc = r.u32();
        const std::string compression = r.string();
        const auto packed = r.bytes(r.u64());
        if (usize > kMaxRecord) throw McapError("mcap: a chunk of " + std::to_string(usize) + " bytes uncompressed");
        if (compression == "zstd") {
          records.resize(static_cast<std::size_t>(usize));
          const std::size_t n = ZSTD_decompressDCtx(dctx.get(), records.data(), records.size(), packed.data(), packed.size());
          if (ZSTD_isError(n)) throw McapError(std::string("mcap: the chunk at byte ") + std::to_string(at) + " does not decompress: " + ZSTD_getErrorName(n));
          if (n != usize) throw McapError("mcap: the chunk at byte " + std::to_string(at) + " decompresses to " + std::to_string(n) + " bytes, not " + std::to_string(usize));
        } else if (compression.empty()) {
          if (packed.size() != usize) throw McapError("mcap: an uncompressed chunk whose size disagrees with its uncompressed_size");
          records.assign(packed.begin(), packed.end());
        } else {
          throw McapError("mcap: the chunk at byte " + std::to_string(at) + " uses compression '" + compression + "' (this reader knows zstd and none)");
        }
        if (ucrc != 0) {
          if (crc32(records) != ucrc) throw McapError("mcap: CRC mismatch in the chunk at byte " + std::to_string(at));
          ++res.chunk_crcs_checked;
        }
        chunk_messages.clear();
        ByteReader in(records, "Chunk records");
        while (!in.done()) {
          const std::uint64_t rec_at = in.pos();
          const std::uint8_t iop = in.u8();
          const auto body = in.bytes(in.u64());
          switch (static_cast<Op>(iop)) {
            case Op::kSchema: walk.schema(parse_schema(body)); break;
            case Op::kChannel: walk.channel(parse_channel(body)); break;
            case Op::kMessage: chunk_messages[rec_at] = walk.message(body); break;
            default: throw McapError("mcap: a " + op_name(iop) + " record inside a chunk");
          }
        }
        chunks_seen[at] = ChunkSeen{kRecordPrefix + len, {}, 0};
        last_chunk_offset = at;
        ++res.chunks;
        break;
      }
      case Op::kMessageIndex: {
        if (in_summary || chunks_seen.empty()) throw McapError("mcap: a Message Index not after a chunk (byte " + std::to_string(at) + ")");
        ByteReader r(content, "Message Index");
        const std::uint16_t channel = r.u16();
        ByteReader entries(r.bytes(r.u32()), "Message Index entries");
        while (!entries.done()) {
          const std::uint64_t t = entries.u64();
          const std::uint64_t off = entries.u64();
          const auto it = chunk_messages.find(off);
          if (it == chunk_messages.end() || it->second.first != channel || it->second.second != t) {
            throw McapError("mcap: the Message Index at byte " + std::to_string(at) + " points at offset " + std::to_string(off) + " where no such message is");
          }
          ++res.index_entries_checked;
        }
        ChunkSeen& c = chunks_seen[last_chunk_offset];
        c.index_offsets[channel] = at;
        c.index_length += kRecordPrefix + len;
        break;
      }
      case Op::kMetadata: {
        if (in_summary) throw McapError("mcap: a Metadata record in the summary section");
        ByteReader r(content, "Metadata");
        res.metadata_names.push_back(r.string());
        res.metadata.push_back(r.string_map());
        metadata_seen.insert(at);
        break;
      }
      case Op::kAttachment: break;  // none of ours; allowed
      case Op::kDataEnd: {
        if (in_summary) throw McapError("mcap: a second Data End record");
        ByteReader r(content, "Data End");
        const std::uint32_t crc = r.u32();
        if (crc != 0) {
          if (crc != data_crc) throw McapError("mcap: the data section's CRC does not match its Data End record");
          res.data_crc_checked = true;
        }
        in_summary = true;
        summary_start = offset;
        break;
      }
      case Op::kStatistics: {
        if (!in_summary) throw McapError("mcap: a Statistics record in the data section");
        ByteReader r(content, "Statistics");
        McapStatistics& s = res.statistics;
        s.message_count = r.u64();
        s.schema_count = r.u16();
        s.channel_count = r.u32();
        s.attachment_count = r.u32();
        s.metadata_count = r.u32();
        s.chunk_count = r.u32();
        s.message_start_time = r.u64();
        s.message_end_time = r.u64();
        ByteReader m(r.bytes(r.u32()), "Statistics channel counts");
        while (!m.done()) {
          const std::uint16_t id = m.u16();
          s.channel_message_counts[id] = m.u64();
        }
        res.has_statistics = true;
        if (s.message_count != res.messages) throw McapError("mcap: Statistics count " + std::to_string(s.message_count) + " messages, the file holds " + std::to_string(res.messages));
        if (s.chunk_count != res.chunks) throw McapError("mcap: Statistics count " + std::to_string(s.chunk_count) + " chunks, the file holds " + std::to_string(res.chunks));
        if (s.channel_count != res.channels.size() || s.schema_count != res.schemas.size()) throw McapError("mcap: Statistics disagree on the number of channels or schemas");
        break;
      }
      case Op::kChunkIndex: {
        if (!in_summary) throw McapError("mcap: a Chunk Index in the data section");
        ByteReader r(content, "Chunk Index");
        (void)r.u64();
        (void)r.u64();
        const std::uint64_t start = r.u64();
        const std::uint64_t length = r.u64();
        std::map<std::uint16_t, std::uint64_t> offsets;
        ByteReader m(r.bytes(r.u32()), "Chunk Index offsets");
        while (!m.done()) {
          const std::uint16_t id = m.u16();
          offsets[id] = m.u64();
        }
        const std::uint64_t index_length = r.u64();
        const auto it = chunks_seen.find(start);
        if (it == chunks_seen.end() || it->second.length != length) throw McapError("mcap: a Chunk Index points at byte " + std::to_string(start) + " where no chunk of that length is");
        if (offsets != it->second.index_offsets || index_length != it->second.index_length) throw McapError("mcap: the Chunk Index of the chunk at byte " + std::to_string(start) + " disagrees with its Message Indexes");
        break;
      }
      case Op::kMetadataIndex: {
        ByteReader r(content, "Metadata Index");
        if (!metadata_seen.contains(r.u64())) throw McapError("mcap: a Metadata Index points where no Metadata record is");
        break;
      }
      case Op::kAttachmentIndex:
      case Op::kSummaryOffset: break;
      case Op::kFooter: {
        ByteReader r(content, "Footer");
        const std::uint64_t fs = r.u64();
        const std::uint64_t fso = r.u64();
        const std::uint32_t crc = r.u32();
        if (fs != 0 && fs != summary_start) throw McapError("mcap: the Footer's summary_start is " + std::to_string(fs) + ", the summary begins at " + std::to_string(summary_start));
        (void)fso;
        summary_crc = crc32_update(summary_crc, prefix);
        summary_crc = crc32_update(summary_crc, std::span<const std::uint8_t>(content.data(), 16));
        if (crc != 0) {
          if (crc != summary_crc) throw McapError("mcap: the summary's CRC does not match its Footer");
          res.summary_crc_checked = true;
        }
        std::array<std::uint8_t, 8> tail{};
        if (file.read(tail.data(), tail.size()) != tail.size() || tail != kMcapMagic) {
          res.truncation = "the Footer is not followed by the closing magic";
          return res;
        }
        res.bytes_read = offset + tail.size();
        res.complete = true;
        return res;
      }
      case Op::kHeader: throw McapError("mcap: a second Header record at byte " + std::to_string(at));
      default: break;  // unknown opcodes are skipped, as the spec asks
    }
    res.bytes_read = offset;
  }
}

}  // namespace picket::recorder
