// the wire between real processes: RGB-D frames, 20 participants, a SIGKILLed peer
#include <signal.h>

#include <catch2/catch.hpp>
#include <algorithm>
#include <chrono>
#include <cstring>
#include <map>
#include <thread>

#include "picket/wire/participant.hpp"
#include "picket/wire/sample.hpp"
#include "process.hpp"
#include "wire_pattern.hpp"

namespace wire = picket::wire;
using picket::testing::ChildProcess;
using namespace std::chrono_literals;

TEST_CASE("two processes exchange RGB-D frames at 15 Hz: >= 95 % delivered, byte-identical, in order",
          "[wire][integration]") {
  picket::testing::isolate_dds();
  constexpr int kWidth = 160, kHeight = 120, kFrames = 45;  // 3 s at 15 Hz
  wire::Participant participant;
  wire::Reader<picket_msg_RgbdFrame> reader(participant, wire::rgbd_topic(1), wire::Profile::kSensor);
  ChildProcess pub({picket::testing::bin_path("picket-wire-probe"), "rgbd-pub", std::to_string(kFrames), "15",
                    std::to_string(kWidth), std::to_string(kHeight)});
  std::vector<std::uint8_t> color;
  std::vector<std::uint16_t> depth;
  int received = 0, corrupt = 0, out_of_order = 0;
  long long last = -1;
  const auto deadline = std::chrono::steady_clock::now() + 15s;
  while (std::chrono::steady_clock::now() < deadline && pub.running()) {
    reader.wait(DDS_MSECS(100));
    auto samples = reader.take();
    for (std::size_t i = 0; i < samples.size(); ++i) {
      if (!samples.info(i).valid_data) continue;
      const picket_msg_RgbdFrame& f = samples[i];
      ++received;
      if (static_cast<long long>(f.frame) <= last) ++out_of_order;
      last = static_cast<long long>(f.frame);
      picket::testing::fill_pattern(f.frame, kWidth, kHeight, color, depth);
      const auto got_color = picket::wire::view(f.color);
      const auto got_depth = picket::wire::view(f.depth_mm);
      const bool same = std::equal(got_color.begin(), got_color.end(), color.begin(), color.end()) &&
                        std::equal(got_depth.begin(), got_depth.end(), depth.begin(), depth.end());
      if (!same) ++corrupt;
    }
  }
  REQUIRE(pub.wait(5s) == 0);
  INFO("received " << received << " of " << kFrames);
  CHECK(received >= (kFrames * 95 + 99) / 100);
  CHECK(corrupt == 0);
  CHECK(out_of_order == 0);
}

TEST_CASE("20 participants on loopback all discover each other", "[wire][integration]") {
  picket::testing::isolate_dds();
  constexpr int kCount = 20;
  std::vector<ChildProcess> children;
  for (int i = 1; i <= kCount; ++i) {
    children.emplace_back(std::vector<std::string>{picket::testing::bin_path("picket-wire-probe"), "presence",
                                                   std::to_string(i), std::to_string(kCount), "20"});
  }
  int ok = 0;
  for (ChildProcess& c : children) {
    if (c.wait(40s) == 0) ++ok;
  }
  CHECK(ok == kCount);
}

TEST_CASE("a peer killed with SIGKILL is seen as gone within 2 s", "[wire][integration]") {
  picket::testing::isolate_dds();
  wire::Participant participant;
  wire::Reader<picket_msg_RobotPresence> reader(participant, std::string(wire::kFleetRobotsTopic),
                                                wire::Profile::kPresence);
  ChildProcess holder({picket::testing::bin_path("picket-wire-probe"), "hold", "7"});
  bool alive = false;
  const auto deadline = std::chrono::steady_clock::now() + 10s;
  while (!alive && std::chrono::steady_clock::now() < deadline) {
    reader.wait(DDS_MSECS(50));
    auto samples = reader.take();
    for (std::size_t i = 0; i < samples.size(); ++i) {
      if (samples.info(i).valid_data && samples[i].robot_id == 7) alive = true;
    }
  }
  REQUIRE(alive);
  const auto killed_at = std::chrono::steady_clock::now();
  holder.signal(SIGKILL);
  REQUIRE(holder.wait(2s).has_value());
  bool gone = false;
  while (!gone && std::chrono::steady_clock::now() < killed_at + 5s) {
    reader.wait(DDS_MSECS(20));
    auto samples = reader.take();
    for (std::size_t i = 0; i < samples.size(); ++i) {
      if (samples.info(i).instance_state != DDS_IST_ALIVE) gone = true;
    }
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - killed_at).count();
  INFO("noticed after " << seconds << " s");
  CHECK(gone);
  CHECK(seconds <= 2.0);
}
