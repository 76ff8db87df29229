// bench_discovery_node: one participant shaped like a picket robot (a shared claims topic written and
// read by everyone, its own sensor reader and command writer), started N times at once by
// scripts/bench_discovery. It reports when it had matched all N claims writers and readers, its
// resident memory before and after discovery, then lives on until the end time so late nodes see it.
//   bench_discovery_node --id I --nodes N --t0-ns T --hold-s S --out FILE
#include <dds/dds.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <string>
#include <thread>

#include "bench_frames.h"

namespace {

dds_entity_t check(dds_entity_t e, const char* call) {
  if (e < 0) throw std::runtime_error(std::string(call) + ": " + dds_strretcode(e));
  return e;
}

// resident memory of this process, kB (VmRSS)
long rss_kb() {
  std::ifstream status("/proc/self/status");
  std::string key;
  long value = 0;
  while (status >> key) {
    if (key == "VmRSS:") {
      status >> value;
      return value;
    }
    status.ignore(1 << 12, '\n');
  }
  return -1;
}

std::string arg(int argc, char** argv, const char* name) {
  for (int i = 1; i + 1 < argc; ++i) {
    if (std::strcmp(argv[i], name) == 0) return argv[i + 1];
  }
  throw std::invalid_argument(std::string("missing ") + name);
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const long id = std::atol(arg(argc, argv, "--id").c_str());
    const long nodes = std::atol(arg(argc, argv, "--nodes").c_str());
    const long long t0_ns = std::atoll(arg(argc, argv, "--t0-ns").c_str());
    const double hold_s = std::atof(arg(argc, argv, "--hold-s").c_str());
    const std::string out_path = arg(argc, argv, "--out");
    if (id < 1 || nodes < 1 || nodes > 4096 || id > nodes) throw std::invalid_argument("need 1 <= --id <= --nodes <= 4096");
    if (!(hold_s > 0.0 && hold_s < 3600.0)) throw std::invalid_argument("--hold-s must be in (0, 3600)");
    const long rss_start = rss_kb();
    const dds_entity_t participant = check(dds_create_participant(DDS_DOMAIN_DEFAULT, nullptr, nullptr), "dds_create_participant");
    const dds_time_t created = dds_time();
    const long rss_participant = rss_kb();
    dds_qos_t* qos = dds_create_qos();
    dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
    dds_qset_durability(qos, DDS_DURABILITY_TRANSIENT_LOCAL);
    dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 1);
    const dds_entity_t claims = check(dds_create_topic(participant, &picket_bench_RgbdSeq_desc, "bench_disc/claims", nullptr, nullptr), "dds_create_topic");
    const dds_entity_t claims_writer = check(dds_create_writer(participant, claims, qos, nullptr), "dds_create_writer");
    const dds_entity_t claims_reader = check(dds_create_reader(participant, claims, qos, nullptr), "dds_create_reader");
    const std::string own = "bench_disc/" + std::to_string(id);
    const dds_entity_t sensor = check(dds_create_topic(participant, &picket_bench_RgbdSeq_desc, (own + "/sensor").c_str(), nullptr, nullptr), "dds_create_topic");
    const dds_entity_t command = check(dds_create_topic(participant, &picket_bench_RgbdSeq_desc, (own + "/command").c_str(), nullptr, nullptr), "dds_create_topic");
    check(dds_create_reader(participant, sensor, qos, nullptr), "dds_create_reader");
    check(dds_create_writer(participant, command, qos, nullptr), "dds_create_writer");
    dds_delete_qos(qos);

    // matched: every node's claims writer and reader (our own included)
    const dds_time_t hold_until = t0_ns + static_cast<dds_time_t>(hold_s * 1e9);
    dds_time_t matched_at = -1;
    while (dds_time() < hold_until) {
      dds_subscription_matched_status_t sub{};
      dds_publication_matched_status_t pub{};
      dds_get_subscription_matched_status(claims_reader, &sub);
      dds_get_publication_matched_status(claims_writer, &pub);
      if (matched_at < 0 && sub.current_count >= nodes && pub.current_count >= nodes) matched_at = dds_time();
      if (matched_at >= 0) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    const long rss_matched = rss_kb();
    std::FILE* out = std::fopen(out_path.c_str(), "w");
    if (out == nullptr) throw std::runtime_error("cannot write " + out_path);
    std::fprintf(out, "id %ld created_ms %.1f matched_ms %.1f own_ms %.1f rss_start_kb %ld rss_participant_kb %ld rss_matched_kb %ld\n",
                 id, static_cast<double>(created - t0_ns) / 1e6,
                 matched_at < 0 ? -1.0 : static_cast<double>(matched_at - t0_ns) / 1e6,
                 matched_at < 0 ? -1.0 : static_cast<double>(matched_at - created) / 1e6, rss_start, rss_participant, rss_matched);
    std::fclose(out);
    // stay until the end time, so late nodes discover this one too
    while (dds_time() < hold_until) std::this_thread::sleep_for(std::chrono::milliseconds(50));
    dds_delete(participant);
    return matched_at < 0 ? 1 : 0;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "bench_discovery_node: %s\n", error.what());
    return 1;
  }
}
