// picket-wire-probe: a small real DDS process the wire tests talk to (publishes frames, announces
// presence, holds a participant until killed)
#include <dds/dds.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "picket/wire/participant.hpp"
#include "wire_pattern.hpp"

namespace wire = picket::wire;

namespace {

int publish_rgbd(int frames, double hz, int width, int height) {
  wire::Participant participant;
  wire::Writer<picket_msg_RgbdFrame> writer(participant, wire::rgbd_topic(1), wire::Profile::kSensor);
  if (!writer.wait_for_readers(1, std::chrono::seconds(10))) {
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
    f.sim_time_ns = static_cast<int64_t>(k) * 64'000'000;
    f.intrinsics.width_px = static_cast<uint16_t>(width);
    f.intrinsics.height_px = static_cast<uint16_t>(height);
    f.color._buffer = color.data();
    f.color._length = f.color._maximum = static_cast<uint32_t>(color.size());
    f.depth_mm._buffer = depth.data();
    f.depth_mm._length = f.depth_mm._maximum = static_cast<uint32_t>(depth.size());
    if (!writer.write(f)) std::fprintf(stderr, "write %d failed\n", k);
    next += std::chrono::duration_cast<std::chrono::steady_clock::duration>(period);
    std::this_thread::sleep_until(next);
  }
  // let reliable retransmits finish before the participant goes
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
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
  p.policy = const_cast<char*>("probe");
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
    if (mode == "rgbd-pub" && argc == 6) {
      return publish_rgbd(std::stoi(argv[2]), std::stod(argv[3]), std::stoi(argv[4]), std::stoi(argv[5]));
    }
    if (mode == "presence" && argc == 5) {
      return presence(static_cast<std::uint32_t>(std::stoul(argv[2])), std::stoul(argv[3]), std::stod(argv[4]),
                      false);
    }
    if (mode == "hold" && argc == 3) return presence(static_cast<std::uint32_t>(std::stoul(argv[2])), 0, 0, true);
    std::fprintf(stderr,
                 "usage: picket-wire-probe rgbd-pub FRAMES HZ W H | presence ID EXPECT TIMEOUT_S | hold ID\n");
    return 64;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "picket-wire-probe: %s\n", e.what());
    return 1;
  }
}
