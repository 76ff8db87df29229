// picket-wire-probe: a small real DDS process the wire tests talk to (publishes frames, announces
// presence, holds a participant until killed)
#include <dds/dds.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <algorithm>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "picket/wire/participant.hpp"
#include "picket/wire/sample.hpp"
#include "wire_pattern.hpp"

namespace wire = picket::wire;

namespace {

std::int64_t now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

// the sensor profile, or the same made best-effort (for the loss measurement in scripts/bench_loss)
wire::Qos frame_qos(bool best_effort) {
  wire::Qos qos = wire::make_qos(wire::Profile::kSensor);
  if (best_effort) dds_qset_reliability(qos.get(), DDS_RELIABILITY_BEST_EFFORT, 0);
  return qos;
}

bool wait_matched(dds_entity_t writer, std::chrono::seconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    dds_publication_matched_status_t st{};
    dds_get_publication_matched_status(writer, &st);
    if (st.current_count > 0) return true;
    if (std::chrono::steady_clock::now() >= deadline) return false;
    dds_sleepfor(DDS_MSECS(10));
  }
}

int publish_rgbd(int frames, double hz, int width, int height, bool best_effort) {
  wire::Participant participant;
  const wire::Qos qos = frame_qos(best_effort);
  wire::Entity topic(wire::check(dds_create_topic(participant.handle(), &picket_msg_RgbdFrame_desc, "robot/1/rgbd",
                                                  qos.get(), nullptr),
                                 "dds_create_topic", "robot/1/rgbd"));
  wire::Entity writer(
      wire::check(dds_create_writer(participant.handle(), topic.handle(), qos.get(), nullptr), "dds_create_writer",
                  "robot/1/rgbd"));
  if (!wait_matched(writer.handle(), std::chrono::seconds(10))) {
    std::fprintf(stderr, "no reader matched\n");
    return 2;
  }
  std::vector<std::uint8_t> color;
  std::vector<std::uint16_t> depth;
  const auto period = std::chrono::duration<double>(1.0 / hz);
  auto next = std::chrono::steady_clock::now();
  for (int k = 0; k < frames; ++k) {
    picket::testing::fill_pattern(static_cast<std::uint64_t>(k), width, height, color, depth);
    picket_msg_RgbdFrame f{};
    f.robot_id = 1;
    f.frame = static_cast<std::uint64_t>(k);
    f.sim_time_ns = now_ns();  // the send time, so the receiver can measure latency
    f.intrinsics.width_px = static_cast<uint16_t>(width);
    f.intrinsics.height_px = static_cast<uint16_t>(height);
    f.color = wire::borrow_seq(color);
    f.depth_mm = wire::borrow_seq(depth);
    if (dds_write(writer.handle(), &f) < 0) std::fprintf(stderr, "write %d failed\n", k);
    next += std::chrono::duration_cast<std::chrono::steady_clock::duration>(period);
    std::this_thread::sleep_until(next);
  }
  // let reliable retransmits finish before the participant goes
  (void)dds_wait_for_acks(writer.handle(), DDS_SECS(5));
  return 0;
}

int subscribe_rgbd(int frames, double timeout_s, bool best_effort) {
  wire::Participant participant;
  const wire::Qos qos = frame_qos(best_effort);
  wire::Entity topic(wire::check(dds_create_topic(participant.handle(), &picket_msg_RgbdFrame_desc, "robot/1/rgbd",
                                                  qos.get(), nullptr),
                                 "dds_create_topic", "robot/1/rgbd"));
  wire::Entity reader(
      wire::check(dds_create_reader(participant.handle(), topic.handle(), qos.get(), nullptr), "dds_create_reader",
                  "robot/1/rgbd"));
  std::set<std::uint64_t> got;
  std::vector<double> latency_ms;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  std::vector<void*> ptrs(16, nullptr);
  std::vector<dds_sample_info_t> infos(16);
  while (std::chrono::steady_clock::now() < deadline && static_cast<int>(got.size()) < frames) {
    const dds_return_t n = dds_take(reader.handle(), ptrs.data(), infos.data(), 16, 16);
    for (dds_return_t i = 0; i < n; ++i) {
      if (!infos[static_cast<std::size_t>(i)].valid_data) continue;
      const auto* f = static_cast<const picket_msg_RgbdFrame*>(ptrs[static_cast<std::size_t>(i)]);
      got.insert(f->frame);
      latency_ms.push_back(static_cast<double>(now_ns() - f->sim_time_ns) / 1e6);
    }
    if (n > 0) dds_return_loan(reader.handle(), ptrs.data(), n);
    dds_sleepfor(DDS_MSECS(1));
  }
  std::sort(latency_ms.begin(), latency_ms.end());
  auto pct = [&](double q) {
    return latency_ms.empty() ? 0.0 : latency_ms[static_cast<std::size_t>(q * static_cast<double>(latency_ms.size() - 1))];
  };
  std::printf("received %zu of %d  latency p50 %.2f ms  p99 %.2f ms\n", got.size(), frames, pct(0.5), pct(0.99));
  return 0;
}

int presence(std::uint32_t id, std::size_t expect, double timeout_s, bool hold) {
  wire::Participant participant;
  wire::Writer<picket_msg_RobotPresence> writer(participant, std::string(wire::kFleetRobotsTopic),
                                                wire::Profile::kPresence);
  wire::Reader<picket_msg_RobotPresence> reader(participant, std::string(wire::kFleetRobotsTopic),
                                                wire::Profile::kPresence);
  picket_msg_RobotPresence p{};
  p.robot_id = id;
  p.session = static_cast<std::uint64_t>(::getpid());
  p.pid = static_cast<std::uint32_t>(::getpid());
  const std::string policy = "probe";
  wire::assign(p.policy, policy);
  writer.write(p);
  std::printf("ready\n");
  std::fflush(stdout);
  if (hold) {
    for (;;) std::this_thread::sleep_for(std::chrono::seconds(1));
  }
  std::set<std::uint32_t> seen;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < deadline) {
    reader.wait(DDS_MSECS(100));
    auto samples = reader.read();
    for (std::size_t i = 0; i < samples.size(); ++i) {
      if (samples.info(i).valid_data) seen.insert(samples[i].robot_id);
    }
    if (seen.size() >= expect) {
      std::printf("seen %zu\n", seen.size());
      std::fflush(stdout);
      // stay a little so that the slower ones still see this one
      std::this_thread::sleep_for(std::chrono::seconds(3));
      return 0;
    }
  }
  std::printf("timeout: seen %zu of %zu\n", seen.size(), expect);
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const std::string mode = argc > 1 ? argv[1] : "";
    const bool best_effort = std::string(argv[argc - 1]) == "best-effort";
    const int args = argc - (best_effort ? 1 : 0);
    if (mode == "rgbd-pub" && args == 6) {
      return publish_rgbd(std::stoi(argv[2]), std::stod(argv[3]), std::stoi(argv[4]), std::stoi(argv[5]),
                          best_effort);
    }
    if (mode == "rgbd-sub" && args == 4) return subscribe_rgbd(std::stoi(argv[2]), std::stod(argv[3]), best_effort);
    if (mode == "presence" && argc == 5) {
      return presence(static_cast<std::uint32_t>(std::stoul(argv[2])), std::stoul(argv[3]), std::stod(argv[4]),
                      false);
    }
    if (mode == "hold" && argc == 3) return presence(static_cast<std::uint32_t>(std::stoul(argv[2])), 0, 0, true);
    std::fprintf(stderr,
                 "usage: picket-wire-probe rgbd-pub FRAMES HZ W H [best-effort] | rgbd-sub FRAMES TIMEOUT_S [best-effort]\n"
                 "       | presence ID EXPECT TIMEOUT_S | hold ID\n");
    return 64;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "picket-wire-probe: %s\n", e.what());
    return 1;
  }
}
