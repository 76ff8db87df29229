// bench_ros2_latency (scripts/bench_ros2): what picket-ros2-bridge adds to what a ROS subscriber sees. One
// process subscribes both sides of a running bridge: the sim's robot/N/sonar and robot/N/rgbd on the fleet
// (as any picket reader does) and the bridge's rt/robot_N/sonar/so0 (Range) and rt/robot_N/camera/image_raw
// (Image) in the ROS domain (reliable, keep-last-10: ROS's default subscriber). A Cyclone listener stamps each
// sample on arrival (CLOCK_MONOTONIC, this process); a ROS sample is matched to its picket sample by robot
// and sim time (the bridge's header stamp), and two latencies are reported per kind:
//   arrival_us:  ROS sample's arrival - picket sample's arrival here: what the bridge adds for a subscriber
//   republish_us: ROS sample's DDS source time (the bridge's write) - picket sample's source time (the sim's
//                write); both CLOCK_REALTIME of this machine
// Usage: bench_ros2_latency --robots N --seconds S --ros-domain D [--warmup S] [--ros-config URI]. Prints
// one JSON line. Run with the fleet's CYCLONEDDS_URI and PICKET_DDS_TAG (scripts/bench_ros2 sets them).
#include <dds/dds.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "picket/ros2/types.hpp"
#include "picket/wire/participant.hpp"
#include "picket/wire/topics.hpp"

#ifndef PICKET_ROS2_CONFIG_PATH
#error "PICKET_ROS2_CONFIG_PATH must name the ROS-side Cyclone config"
#endif

namespace {

using Clock = std::chrono::steady_clock;
constexpr std::uint32_t kTake = 32;

enum class Kind : std::uint8_t { kSonar, kImage };
enum class Side : std::uint8_t { kPicket, kRos };

struct Arrival {
  std::uint32_t robot;
  std::int64_t stamp_ns;   // sim time
  std::int64_t arrival_ns; // monotonic, here
  std::int64_t source_ns;  // DDS source timestamp (the writer's realtime clock)
};

struct Log {
  std::mutex mutex;
  std::vector<Arrival> at[2][2];  // [kind][side]
  std::atomic<bool> recording[2]{false, false};  // per side
  void add(Kind k, Side s, const Arrival& a) {
    if (!recording[static_cast<int>(s)].load(std::memory_order_relaxed)) return;
    std::lock_guard lock(mutex);
    at[static_cast<int>(k)][static_cast<int>(s)].push_back(a);
  }
};

std::int64_t mono_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now().time_since_epoch()).count();
}

// what a listener needs to know about its reader
struct Tap {
  Log* log;
  Kind kind;
  Side side;
  std::uint32_t robot;
};

template <class T>
std::int64_t stamp_of(const T& sample);
template <>
std::int64_t stamp_of(const picket_msg_SonarScan& s) { return s.sim_time_ns; }
template <>
std::int64_t stamp_of(const picket_msg_RgbdFrame& f) { return f.sim_time_ns; }
template <>
std::int64_t stamp_of(const picket::ros2::Range& r) {
  return static_cast<std::int64_t>(r.header.stamp.sec) * 1'000'000'000 + r.header.stamp.nanosec;
}
template <>
std::int64_t stamp_of(const picket::ros2::Image& i) {
  return static_cast<std::int64_t>(i.header.stamp.sec) * 1'000'000'000 + i.header.stamp.nanosec;
}

// on Cyclone's receive thread: take everything, stamp it now
template <class T>
void on_data(dds_entity_t reader, void* arg) {
  const std::int64_t now = mono_ns();
  const Tap* tap = static_cast<const Tap*>(arg);
  void* ptrs[kTake] = {};
  dds_sample_info_t infos[kTake];
  for (;;) {
    const dds_return_t n = dds_take(reader, ptrs, infos, kTake, kTake);
    if (n <= 0) return;
    for (dds_return_t i = 0; i < n; ++i) {
      if (!infos[i].valid_data) continue;
      tap->log->add(tap->kind, tap->side,
                    {tap->robot, stamp_of(*static_cast<const T*>(ptrs[i])), now, infos[i].source_timestamp});
    }
    (void)dds_return_loan(reader, ptrs, n);
    if (n < static_cast<dds_return_t>(kTake)) return;
  }
}

dds_entity_t check(dds_entity_t e, const char* what) {
  if (e < 0) throw std::runtime_error(std::string(what) + ": " + dds_strretcode(e));
  return e;
}

template <class T>
void subscribe(dds_entity_t participant, const std::string& topic, const dds_qos_t* qos, Tap* tap) {
  const dds_entity_t t = check(dds_create_topic(participant, picket::wire::TypeSupport<T>::descriptor(), topic.c_str(),
                                                qos, nullptr),
                               "dds_create_topic");
  dds_listener_t* l = dds_create_listener(tap);
  dds_lset_data_available(l, on_data<T>);
  (void)check(dds_create_reader(participant, t, qos, l), "dds_create_reader");
  dds_delete_listener(l);
}

struct Stats {
  std::size_t matched{0};
  double p50_us{0}, p99_us{0}, max_us{0};
};
Stats stats(std::vector<double> v) {
  Stats s;
  s.matched = v.size();
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  auto rank = [&](double q) { return v[std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size())))]; };
  s.p50_us = rank(0.50);
  s.p99_us = rank(0.99);
  s.max_us = v.back();
  return s;
}

std::string json(const char* name, const Log& log, Kind k) {
  const auto& picket = log.at[static_cast<int>(k)][0];
  const auto& ros = log.at[static_cast<int>(k)][1];
  std::map<std::pair<std::uint32_t, std::int64_t>, const Arrival*> by_key;
  for (const Arrival& a : picket) by_key.emplace(std::make_pair(a.robot, a.stamp_ns), &a);
  std::vector<double> arrival, republish;
  std::size_t unmatched = 0;
  for (const Arrival& r : ros) {
    const auto it = by_key.find({r.robot, r.stamp_ns});
    if (it == by_key.end()) {
      ++unmatched;
      continue;
    }
    arrival.push_back(static_cast<double>(r.arrival_ns - it->second->arrival_ns) / 1e3);
    republish.push_back(static_cast<double>(r.source_ns - it->second->source_ns) / 1e3);
  }
  const Stats a = stats(arrival);
  const Stats p = stats(republish);
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "\"%s\": {\"picket_samples\": %zu, \"ros_samples\": %zu, \"matched\": %zu, \"unmatched\": %zu, "
                "\"arrival_us\": {\"p50\": %.1f, \"p99\": %.1f, \"max\": %.1f}, "
                "\"republish_us\": {\"p50\": %.1f, \"p99\": %.1f, \"max\": %.1f}}",
                name, picket.size(), ros.size(), a.matched, unmatched, a.p50_us, a.p99_us, a.max_us, p.p50_us,
                p.p99_us, p.max_us);
  return buf;
}

}  // namespace

int main(int argc, char** argv) {
  int robots = 4;
  double seconds = 30.0;
  double warmup = 3.0;
  long ros_domain = -1;
  std::string config = std::string("file://") + PICKET_ROS2_CONFIG_PATH;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) throw std::invalid_argument(a + " needs a value");
      return argv[++i];
    };
    try {
      if (a == "--robots") robots = std::stoi(next());
      else if (a == "--seconds") seconds = std::stod(next());
      else if (a == "--warmup") warmup = std::stod(next());
      else if (a == "--ros-domain") ros_domain = std::stol(next());
      else if (a == "--ros-config") config = next();
      else throw std::invalid_argument("unknown argument " + a);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "bench_ros2_latency: %s\n", e.what());
      return 2;
    }
  }
  if (robots < 1 || robots > 256 || seconds <= 0 || warmup < 0 || ros_domain < 0 || ros_domain > 232) {
    std::fprintf(stderr, "bench_ros2_latency: need --robots 1..256, --seconds > 0, --ros-domain 0..232\n");
    return 2;
  }
  try {
    picket::wire::ensure_loopback_config();
    Log log;
    std::vector<std::unique_ptr<Tap>> taps;
    auto tap = [&](Kind k, Side s, std::uint32_t robot) {
      taps.push_back(std::make_unique<Tap>(Tap{&log, k, s, robot}));
      return taps.back().get();
    };
    picket::wire::Participant fleet;
    const picket::wire::Qos sensor = picket::wire::make_qos(picket::wire::Profile::kSensor);
    const dds_entity_t ros_domain_entity =
        check(dds_create_domain(static_cast<dds_domainid_t>(ros_domain), config.c_str()), "dds_create_domain");
    const dds_entity_t ros = check(dds_create_participant(static_cast<dds_domainid_t>(ros_domain), nullptr, nullptr),
                                   "dds_create_participant");
    // ROS's default subscriber: reliable, volatile, keep-last-10
    dds_qos_t* ros_qos = dds_create_qos();
    dds_qset_reliability(ros_qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
    dds_qset_durability(ros_qos, DDS_DURABILITY_VOLATILE);
    dds_qset_history(ros_qos, DDS_HISTORY_KEEP_LAST, 10);
    for (int r = 1; r <= robots; ++r) {
      const auto id = static_cast<std::uint32_t>(r);
      const std::string ns = "rt/robot_" + std::to_string(r) + "/";
      subscribe<picket_msg_SonarScan>(fleet.handle(), picket::wire::sonar_topic(id), sensor.get(), tap(Kind::kSonar, Side::kPicket, id));
      subscribe<picket_msg_RgbdFrame>(fleet.handle(), picket::wire::rgbd_topic(id), sensor.get(), tap(Kind::kImage, Side::kPicket, id));
      subscribe<picket::ros2::Range>(ros, ns + "sonar/so0", ros_qos, tap(Kind::kSonar, Side::kRos, id));
      subscribe<picket::ros2::Image>(ros, ns + "camera/image_raw", ros_qos, tap(Kind::kImage, Side::kRos, id));
    }
    dds_delete_qos(ros_qos);
    std::this_thread::sleep_for(std::chrono::duration<double>(warmup));  // discovery
    log.recording[0] = true;
    log.recording[1] = true;
    std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
    log.recording[0] = false;
    std::this_thread::sleep_for(std::chrono::milliseconds(200));  // the ROS samples of the last frames seen
    log.recording[1] = false;
    (void)dds_delete(ros);
    (void)dds_delete(ros_domain_entity);
    std::lock_guard lock(log.mutex);
    std::printf("{\"robots\": %d, \"seconds\": %.1f, %s, %s}\n", robots, seconds, json("sonar_range", log, Kind::kSonar).c_str(),
                json("image_rgb8", log, Kind::kImage).c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_ros2_latency: %s\n", e.what());
    return 1;
  }
}
