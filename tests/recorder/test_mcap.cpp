// the MCAP writer, read back by our reader: records, indexes, statistics and every CRC; a file cut off
// mid-chunk reads up to its last complete chunk; a flipped byte is caught; a full disk is a clear error
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "picket/recorder/crc32.hpp"
#include "picket/recorder/mcap_reader.hpp"
#include "picket/recorder/mcap_writer.hpp"
#include "process.hpp"

using namespace picket::recorder;
namespace fs = std::filesystem;

namespace {

std::vector<std::uint8_t> bytes_of(const std::string& s) { return std::vector<std::uint8_t>(s.begin(), s.end()); }

std::vector<std::uint8_t> slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::vector<std::uint8_t>((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

void spit(const fs::path& p, const std::vector<std::uint8_t>& b) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(b.size()));
}

struct Got {
  std::string topic;
  std::uint32_t sequence;
  std::uint64_t log_time, publish_time;
  std::string data;
};

McapReadResult read_all(const fs::path& p, std::vector<Got>& got) {
  return read_mcap(p, [&](const McapChannel& c, const McapMessage& m) {
    got.push_back({c.topic, m.sequence, m.log_time, m.publish_time, std::string(m.data.begin(), m.data.end())});
  });
}

// a message whose payload tells its number (and is long enough to fill chunks)
std::string payload(int i) { return "message " + std::to_string(i) + " " + std::string(static_cast<std::size_t>(100 + i % 37), 'x'); }

}  // namespace

TEST_CASE("crc32 is IEEE CRC-32 and continues across pieces", "[mcap]") {
  CHECK(crc32(bytes_of("123456789")) == 0xCBF43926U);  // the standard check value
  CHECK(crc32(bytes_of("")) == 0U);
  const auto all = bytes_of("The quick brown fox jumps over the lazy dog");
  CHECK(crc32(all) == 0x414FA339U);
  for (std::size_t cut = 0; cut <= all.size(); ++cut) {
    const std::span<const std::uint8_t> s(all);
    CHECK(crc32_update(crc32(s.first(cut)), s.subspan(cut)) == 0x414FA339U);
  }
}

TEST_CASE("what the writer writes, our reader reads back with every CRC and index checked", "[mcap]") {
  const fs::path dir = picket::testing::make_temp_dir("mcap");
  const bool compress = GENERATE(true, false);
  const fs::path file = dir / (compress ? "z.mcap" : "plain.mcap");
  McapWriterOptions opt;
  opt.compress = compress;
  opt.chunk_size = 4096;  // many chunks
  opt.profile = "x-picket";
  McapWriterStats stats;
  {
    McapWriter w(file, opt);
    const auto s1 = w.add_schema("picket::msg::A", "omgidl", "module picket { module msg { struct A { long x; }; }; };");
    const auto c1 = w.add_channel(s1, "sim/truth", "cdr", {{"dds_writer_guid", "01.02"}});
    const auto c2 = w.add_channel(s1, "fleet/claims", "cdr");
    w.add_metadata("run", {{"scenario", "thesis"}, {"robots", "4"}});
    for (int i = 0; i < 500; ++i) {
      const auto p = bytes_of(payload(i));
      w.write(i % 3 == 0 ? c2 : c1, static_cast<std::uint32_t>(i), 1000 + static_cast<std::uint64_t>(i) * 10,
              900 + static_cast<std::uint64_t>(i) * 10, p);
      if (i == 250) {
        // a channel added mid-file lands in the open chunk, before its first message
        const auto c3 = w.add_channel(s1, "robot/7/sonar", "cdr");
        w.write(c3, 0, 3000, 3000, bytes_of("late"));
      }
    }
    w.close();
    stats = w.stats();
    CHECK(w.closed());
  }
  CHECK(stats.messages == 501);
  CHECK(stats.chunks > 10);
  std::vector<Got> got;
  const McapReadResult r = read_all(file, got);
  INFO(r.truncation);
  CHECK(r.complete);
  CHECK(r.profile == "x-picket");
  CHECK(r.messages == 501);
  CHECK(r.chunks == stats.chunks);
  CHECK(r.data_crc_checked);
  CHECK(r.summary_crc_checked);
  CHECK(r.chunk_crcs_checked == stats.chunks);
  CHECK(r.index_entries_checked == 501);
  REQUIRE(r.has_statistics);
  CHECK(r.statistics.message_count == 501);
  CHECK(r.statistics.channel_count == 3);
  CHECK(r.statistics.schema_count == 1);
  CHECK(r.statistics.metadata_count == 1);
  CHECK(r.statistics.message_start_time == 1000);
  CHECK(r.statistics.message_end_time == 5990);
  CHECK(r.statistics.channel_message_counts.at(3) == 1);
  CHECK(r.channels.at(1).metadata.at("dds_writer_guid") == "01.02");
  CHECK(r.schemas.at(1).encoding == "omgidl");
  REQUIRE(r.metadata.size() == 1);
  CHECK(r.metadata[0].at("scenario") == "thesis");
  REQUIRE(got.size() == 501);
  // in write order, payload and times as given
  std::size_t k = 0;
  for (int i = 0; i < 500; ++i, ++k) {
    REQUIRE(got[k].data == payload(i));
    CHECK(got[k].sequence == static_cast<std::uint32_t>(i));
    CHECK(got[k].log_time == 1000 + static_cast<std::uint64_t>(i) * 10);
    CHECK(got[k].publish_time == 900 + static_cast<std::uint64_t>(i) * 10);
    CHECK(got[k].topic == (i % 3 == 0 ? "fleet/claims" : "sim/truth"));
    if (i == 250) {
      ++k;
      CHECK(got[k].topic == "robot/7/sonar");
      CHECK(got[k].data == "late");
    }
  }
  if (compress) {
    // repetitive payloads compress: zstd did its job
    CHECK(fs::file_size(file) < stats.bytes_in / 2);
  }
}

TEST_CASE("an empty recording is a valid file", "[mcap]") {
  const fs::path file = fs::path(picket::testing::make_temp_dir("mcap")) / "empty.mcap";
  McapWriter(file).close();
  std::vector<Got> got;
  const McapReadResult r = read_all(file, got);
  CHECK(r.complete);
  CHECK(r.messages == 0);
  CHECK(r.statistics.message_start_time == 0);
  CHECK(got.empty());
}

TEST_CASE("a file cut off mid-chunk is read up to its last complete chunk", "[mcap]") {
  const fs::path dir = picket::testing::make_temp_dir("mcap");
  const fs::path file = dir / "cut.mcap";
  McapWriterOptions opt;
  opt.chunk_size = 2048;
  std::vector<std::uint64_t> sizes_after_chunk;  // file size after each chunk, and the messages in it
  std::vector<std::uint64_t> messages_at_chunk;
  {
    McapWriter w(file, opt);
    const auto s = w.add_schema("S", "omgidl", "struct S { long x; };");
    const auto c = w.add_channel(s, "t", "cdr");
    for (int i = 0; i < 200; ++i) {
      const std::uint64_t chunks = w.stats().chunks;
      w.write(c, static_cast<std::uint32_t>(i), static_cast<std::uint64_t>(i), static_cast<std::uint64_t>(i),
              bytes_of(payload(i)));
      if (w.stats().chunks != chunks) {
        sizes_after_chunk.push_back(w.stats().file_bytes);
        messages_at_chunk.push_back(w.stats().messages);
      }
    }
    // killed here: the process dies without close() (the destructor would close; copy the file as it is)
    fs::copy_file(file, dir / "killed.mcap");
  }
  REQUIRE(sizes_after_chunk.size() >= 3);
  // the file as a killed recorder leaves it: complete chunks only, no summary
  {
    std::vector<Got> got;
    const McapReadResult r = read_all(dir / "killed.mcap", got);
    CHECK_FALSE(r.complete);
    CHECK(r.truncation.find("Data End") != std::string::npos);
    CHECK(r.messages == messages_at_chunk.back());
    CHECK(got.size() == messages_at_chunk.back());
  }
  // torn in the middle of the third chunk (a full disk): the first two are read, the rest is reported
  const auto full = slurp(file);
  const std::size_t cut = static_cast<std::size_t>((sizes_after_chunk[1] + sizes_after_chunk[2]) / 2);
  spit(dir / "torn.mcap", std::vector<std::uint8_t>(full.begin(), full.begin() + static_cast<std::ptrdiff_t>(cut)));
  std::vector<Got> got;
  const McapReadResult r = read_all(dir / "torn.mcap", got);
  CHECK_FALSE(r.complete);
  CHECK(r.truncation.find("Chunk") != std::string::npos);
  CHECK(r.chunks == 2);
  CHECK(got.size() == messages_at_chunk[1]);
  CHECK(r.bytes_read == sizes_after_chunk[1]);
  for (std::size_t i = 0; i < got.size(); ++i) CHECK(got[i].data == payload(static_cast<int>(i)));
}

TEST_CASE("a flipped byte anywhere is caught, never read as data", "[mcap]") {
  const fs::path dir = picket::testing::make_temp_dir("mcap");
  const fs::path file = dir / "ok.mcap";
  McapWriterOptions opt;
  opt.chunk_size = 1024;
  opt.compress = GENERATE(true, false);
  {
    McapWriter w(file, opt);
    const auto c = w.add_channel(w.add_schema("S", "omgidl", "struct S { long x; };"), "t", "cdr");
    for (int i = 0; i < 60; ++i) w.write(c, 0, static_cast<std::uint64_t>(i), 0, bytes_of(payload(i)));
    w.close();
  }
  const auto good = slurp(file);
  int caught = 0;
  int tried = 0;
  // every 29th byte past the magic (a prime: it lands on every field kind): a corrupt file either throws or
  // (in a length field) reads as cut off,
  // but never hands over the same messages as if nothing happened
  for (std::size_t at = 8; at + 8 < good.size(); at += 29) {
    auto bad = good;
    bad[at] ^= 0x5A;
    spit(dir / "bad.mcap", bad);
    ++tried;
    try {
      std::vector<Got> got;
      const McapReadResult r = read_all(dir / "bad.mcap", got);
      if (!r.complete) ++caught;
    } catch (const McapError&) {
      ++caught;
    }
  }
  CHECK(caught == tried);
}

TEST_CASE("a full disk is a clear error, and nothing is written after it", "[mcap]") {
  if (!fs::exists("/dev/full")) FAIL("no /dev/full on this machine");
  McapWriterOptions opt;
  opt.chunk_size = 1024;
  try {
    McapWriter w("/dev/full", opt);
    FAIL("the header went to /dev/full without an error");
  } catch (const McapError& e) {
    CHECK(std::string(e.what()).find("No space left on device") != std::string::npos);
  }
}

TEST_CASE("a file that is not MCAP is refused with a clear error", "[mcap]") {
  const fs::path file = fs::path(picket::testing::make_temp_dir("mcap")) / "not.mcap";
  spit(file, bytes_of("{\"json\": true}\n"));
  CHECK_THROWS_WITH(read_mcap(file, nullptr), Catch::Contains("does not begin with the MCAP magic"));
  CHECK_THROWS_WITH(read_mcap(file.string() + ".missing", nullptr), Catch::Contains("cannot open"));
}
