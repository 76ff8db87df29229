// bench_shm: 160x120 RGB-D frames (96 KB) from one publisher process to one process per robot, at the
// sensor rate, in one of three ways: the sequence type over loopback UDP (what robot/<id>/rgbd does),
// a fixed-size type over UDP, and the fixed-size type through iceoryx shared memory (a loaned sample,
// zero-copy; needs iox-roudi and a config with SharedMemory enabled). Each receiver checks every byte
// and writes its one-way latencies and its CPU time; scripts/bench_shm runs the fleet and sums up.
//   bench_shm pub --robots N --mode seq|fixed|loan --seconds S [--rate HZ]
//   bench_shm sub --robot I --mode seq|fixed|loan --out FILE
#include <dds/dds.h>
#include <dds/ddsc/dds_loan_api.h>
#include <sys/resource.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "bench_frames.h"
#include "picket/wire/sample.hpp"

namespace {

constexpr std::size_t kColorBytes = picket_bench_kColorBytes;
constexpr std::size_t kDepthPixels = picket_bench_kDepthPixels;
constexpr std::size_t kDepthBytes = kDepthPixels * sizeof(std::uint16_t);
constexpr std::uint64_t kEndFrame = ~0ULL;  // the publisher's last sample: receivers stop

enum class Mode { kSeq, kFixed, kLoan };

Mode parse_mode(const std::string& s) {
  if (s == "seq") return Mode::kSeq;
  if (s == "fixed") return Mode::kFixed;
  if (s == "loan") return Mode::kLoan;
  throw std::invalid_argument("--mode must be seq, fixed or loan, not '" + s + "'");
}

dds_entity_t check(dds_entity_t e, const char* call) {
  if (e < 0) throw std::runtime_error(std::string(call) + ": " + dds_strretcode(e));
  return e;
}

// the bytes of frame `frame` of robot `robot`: a fixed pattern read from an offset both sides compute
struct Pattern {
  Pattern() : bytes(kColorBytes + kDepthBytes + 256) {
    for (std::size_t j = 0; j < bytes.size(); ++j) bytes[j] = static_cast<std::uint8_t>(j * 131U + (j >> 8));
  }
  static std::size_t offset(std::uint32_t robot, std::uint64_t frame) { return (frame * 7U + robot) % 256U; }
  const std::uint8_t* color(std::uint32_t robot, std::uint64_t frame) const { return bytes.data() + offset(robot, frame); }
  const std::uint8_t* depth(std::uint32_t robot, std::uint64_t frame) const {
    return bytes.data() + kColorBytes + offset(robot, frame);
  }
  std::vector<std::uint8_t> bytes;
};

// sensor QoS as picket's kSensor profile (reliable, keep-last-1, volatile), which iceoryx accepts
dds_qos_t* sensor_qos() {
  dds_qos_t* q = dds_create_qos();
  dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
  dds_qset_history(q, DDS_HISTORY_KEEP_LAST, 1);
  dds_qset_durability(q, DDS_DURABILITY_VOLATILE);
  return q;
}

std::string topic_name(std::uint32_t robot) { return "bench_shm/" + std::to_string(robot) + "/rgbd"; }

const dds_topic_descriptor_t* descriptor(Mode mode) {
  return mode == Mode::kSeq ? &picket_bench_RgbdSeq_desc : &picket_bench_RgbdFixed_desc;
}

double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec) * 1e-6;
}

std::string arg(int argc, char** argv, const char* name, const char* fallback) {
  for (int i = 2; i + 1 < argc; ++i) {
    if (std::strcmp(argv[i], name) == 0) return argv[i + 1];
  }
  if (fallback == nullptr) throw std::invalid_argument(std::string("missing ") + name);
  return fallback;
}

int publish(int robots, Mode mode, double seconds, double rate_hz) {
  if (robots < 1 || robots > 1024) throw std::invalid_argument("--robots must be 1..1024");
  if (!(seconds > 0.0 && seconds < 3600.0)) throw std::invalid_argument("--seconds must be in (0, 3600)");
  if (!(rate_hz > 0.0 && rate_hz <= 1000.0)) throw std::invalid_argument("--rate must be in (0, 1000]");
  const Pattern pattern;
  const dds_entity_t participant = check(dds_create_participant(DDS_DOMAIN_DEFAULT, nullptr, nullptr), "dds_create_participant");
  dds_qos_t* qos = sensor_qos();
  std::vector<dds_entity_t> writers;
  for (int r = 1; r <= robots; ++r) {
    const dds_entity_t topic =
        check(dds_create_topic(participant, descriptor(mode), topic_name(static_cast<std::uint32_t>(r)).c_str(), nullptr, nullptr),
              "dds_create_topic");
    writers.push_back(check(dds_create_writer(participant, topic, qos, nullptr), "dds_create_writer"));
  }
  dds_delete_qos(qos);
  const bool shm = dds_is_shared_memory_available(writers[0]);
  const bool loan = dds_is_loan_available(writers[0]);
  if (mode == Mode::kLoan && !(shm && loan)) {
    std::fprintf(stderr, "bench_shm pub: shared memory %s, loans %s: the loan mode needs both (iox-roudi running, "
                 "SharedMemory enabled)\n", shm ? "available" : "unavailable", loan ? "available" : "unavailable");
    dds_delete(participant);
    return 2;
  }
  // every receiver matched before the first frame
  const auto t0 = std::chrono::steady_clock::now();
  for (const dds_entity_t w : writers) {
    for (;;) {
      dds_publication_matched_status_t st{};
      dds_get_publication_matched_status(w, &st);
      if (st.current_count > 0) break;
      if (std::chrono::steady_clock::now() - t0 > std::chrono::seconds(120)) {
        std::fprintf(stderr, "bench_shm pub: receivers missing after 120 s\n");
        dds_delete(participant);
        return 3;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // let the readers' side settle too
  const double cpu0 = cpu_seconds();
  const auto period = std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(1.0 / rate_hz));
  const auto frames = static_cast<std::uint64_t>(seconds * rate_hz);
  picket_bench_RgbdFixed* fixed = mode == Mode::kFixed ? new picket_bench_RgbdFixed{} : nullptr;
  std::vector<std::uint8_t> color(kColorBytes);
  std::vector<std::uint16_t> depth(kDepthPixels);
  auto next = std::chrono::steady_clock::now();
  std::uint64_t failed = 0;
  for (std::uint64_t f = 0; f <= frames; ++f) {
    const bool end = f == frames;
    const std::uint64_t frame = end ? kEndFrame : f;
    for (int r = 1; r <= robots; ++r) {
      const auto robot = static_cast<std::uint32_t>(r);
      const dds_entity_t w = writers[static_cast<std::size_t>(r - 1)];
      dds_return_t rc = DDS_RETCODE_OK;
      if (mode == Mode::kSeq) {
        // the renderer's buffers, borrowed by the sample as sim_server does
        std::memcpy(color.data(), pattern.color(robot, frame), kColorBytes);
        std::memcpy(depth.data(), pattern.depth(robot, frame), kDepthBytes);
        picket_bench_RgbdSeq s{};
        s.robot_id = robot;
        s.frame = frame;
        s.color = picket::wire::borrow_seq(color);
        s.depth_mm = picket::wire::borrow_seq(depth);
        s.sent_ns = dds_time();
        rc = dds_write(w, &s);
      } else {
        void* chunk = nullptr;
        picket_bench_RgbdFixed* s = fixed;
        if (mode == Mode::kLoan) {
          rc = dds_loan_sample(w, &chunk);
          s = static_cast<picket_bench_RgbdFixed*>(chunk);
        }
        if (rc == DDS_RETCODE_OK) {
          std::memcpy(s->color, pattern.color(robot, frame), kColorBytes);
          std::memcpy(s->depth_mm, pattern.depth(robot, frame), kDepthBytes);
          s->robot_id = robot;
          s->frame = frame;
          s->sent_ns = dds_time();
          rc = dds_write(w, s);
        }
      }
      if (rc != DDS_RETCODE_OK) ++failed;
    }
    next += period;
    std::this_thread::sleep_until(next);
  }
  const double cpu = cpu_seconds() - cpu0;
  delete fixed;
  std::printf("pub robots %d mode %d frames %llu failed %llu cpu_s %.4f shm %d\n", robots, static_cast<int>(mode),
              static_cast<unsigned long long>(frames * static_cast<std::uint64_t>(robots)),
              static_cast<unsigned long long>(failed), cpu, shm ? 1 : 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  dds_delete(participant);
  return failed == 0 ? 0 : 1;
}

int subscribe(std::uint32_t robot, Mode mode, const std::string& out_path) {
  const Pattern pattern;
  const dds_entity_t participant = check(dds_create_participant(DDS_DOMAIN_DEFAULT, nullptr, nullptr), "dds_create_participant");
  const dds_entity_t topic =
      check(dds_create_topic(participant, descriptor(mode), topic_name(robot).c_str(), nullptr, nullptr), "dds_create_topic");
  dds_qos_t* qos = sensor_qos();
  const dds_entity_t reader = check(dds_create_reader(participant, topic, qos, nullptr), "dds_create_reader");
  dds_delete_qos(qos);
  const dds_entity_t waitset = check(dds_create_waitset(participant), "dds_create_waitset");
  check(dds_set_status_mask(reader, DDS_DATA_AVAILABLE_STATUS), "dds_set_status_mask");
  check(dds_waitset_attach(waitset, reader, reader), "dds_waitset_attach");
  std::vector<std::int64_t> latency_ns;
  latency_ns.reserve(4096);
  std::uint64_t bad = 0;
  double cpu0 = -1.0;
  bool done = false;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(20);
  while (!done && std::chrono::steady_clock::now() < deadline) {
    dds_waitset_wait(waitset, nullptr, 0, DDS_SECS(1));
    void* samples[4] = {nullptr, nullptr, nullptr, nullptr};
    dds_sample_info_t infos[4];
    const dds_return_t n = dds_take(reader, samples, infos, 4, 4);  // null buffers: Cyclone lends the samples
    const std::int64_t now = dds_time();
    for (dds_return_t i = 0; i < n; ++i) {
      if (!infos[i].valid_data) continue;
      std::uint64_t frame = 0;
      const std::uint8_t* color = nullptr;
      const std::uint8_t* depth = nullptr;
      std::int64_t sent = 0;
      bool sizes_ok = true;
      if (mode == Mode::kSeq) {
        const auto* s = static_cast<const picket_bench_RgbdSeq*>(samples[i]);
        frame = s->frame;
        sent = s->sent_ns;
        const auto c = picket::wire::view(s->color);
        const auto d = picket::wire::view(s->depth_mm);
        color = c.data();
        depth = reinterpret_cast<const std::uint8_t*>(d.data());
        sizes_ok = c.size() == kColorBytes && d.size() == kDepthPixels && s->robot_id == robot;
      } else {
        const auto* s = static_cast<const picket_bench_RgbdFixed*>(samples[i]);
        frame = s->frame;
        sent = s->sent_ns;
        color = s->color;
        depth = reinterpret_cast<const std::uint8_t*>(s->depth_mm);
        sizes_ok = s->robot_id == robot;
      }
      if (frame == kEndFrame) {
        done = true;
        continue;
      }
      if (cpu0 < 0.0) cpu0 = cpu_seconds();
      latency_ns.push_back(now - sent);
      // every byte as sent: the shared-memory path must hand over the bytes UDP does
      if (!sizes_ok || std::memcmp(color, pattern.color(robot, frame), kColorBytes) != 0 ||
          std::memcmp(depth, pattern.depth(robot, frame), kDepthBytes) != 0) {
        ++bad;
      }
    }
    if (n > 0) dds_return_loan(reader, samples, n);
  }
  const double cpu = cpu0 < 0.0 ? 0.0 : cpu_seconds() - cpu0;
  std::FILE* out = std::fopen(out_path.c_str(), "w");
  if (out == nullptr) throw std::runtime_error("cannot write " + out_path);
  std::fprintf(out, "robot %u frames %zu bad %llu cpu_s %.4f shm %d end %d\n", robot, latency_ns.size(),
               static_cast<unsigned long long>(bad), cpu, dds_is_shared_memory_available(reader) ? 1 : 0, done ? 1 : 0);
  for (const std::int64_t l : latency_ns) std::fprintf(out, "%lld\n", static_cast<long long>(l));
  std::fclose(out);
  dds_delete(participant);
  return bad == 0 && done ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    if (argc < 2) throw std::invalid_argument("usage: bench_shm pub|sub [options] (see the file's head)");
    const std::string role = argv[1];
    const Mode mode = parse_mode(arg(argc, argv, "--mode", "seq"));
    if (role == "pub") {
      return publish(std::atoi(arg(argc, argv, "--robots", "4").c_str()), mode,
                     std::atof(arg(argc, argv, "--seconds", "10").c_str()), std::atof(arg(argc, argv, "--rate", "15.625").c_str()));
    }
    if (role == "sub") {
      const long robot = std::atol(arg(argc, argv, "--robot", nullptr).c_str());
      if (robot < 1 || robot > 1024) throw std::invalid_argument("--robot must be 1..1024");
      return subscribe(static_cast<std::uint32_t>(robot), mode, arg(argc, argv, "--out", nullptr));
    }
    throw std::invalid_argument("role must be pub or sub, not '" + role + "'");
  } catch (const std::exception& error) {
    std::fprintf(stderr, "bench_shm: %s\n", error.what());
    return 1;
  }
}
