// one robot's link to the wire (its sensor writers and wheels reader) and the server's bookkeeping of it
#pragma once

#include <chrono>
#include <cstdint>
#include <deque>
#include <optional>
#include <span>
#include <vector>

#include "picket/sim/answer_ledger.hpp"
#include "picket/render/renderer.hpp"
#include "picket/sim/command_gate.hpp"
#include "picket/wire/participant.hpp"

namespace picket::sim {

// a frame held back by injected latency, with its own copy of the images
struct DelayedFrame {
  std::chrono::steady_clock::time_point due;  // when it may be sent
  picket_msg_SonarScan sonar{};               // plain data: copied whole
  bool has_rgbd{false};
  picket_msg_CameraIntrinsics intrinsics{};
  std::uint64_t frame{0};
  std::int64_t sim_time_ns{0};
  std::vector<std::uint8_t> rgb;
  std::vector<std::uint16_t> depth_mm;
};

struct RobotLink {
  RobotLink(const wire::Participant& p, std::uint32_t id, double watchdog_s)
      : robot_id(id),
        sonar(p, wire::sonar_topic(id), wire::Profile::kSensor),
        rgbd(p, wire::rgbd_topic(id), wire::Profile::kSensor),
        wheels(p, wire::wheels_topic(id), wire::Profile::kCommand),
        watchdog(watchdog_s) {}
  // True once the robot's process is matched both ways (its sonar reader, its wheels writer): before
  // that a frame would be lost to discovery, and a lockstep run would wait a timeout for its answer.
  bool linked() {
    if (!linked_) linked_ = sonar.matched_readers() > 0 && !wheels.matched_publications().empty();
    return linked_;
  }
  // Publishes a sonar frame. The sonar goes last: robots decide on the sonar frame, so the image is
  // already there; the clock is read before the write, which returns only after local delivery (a robot
  // may have answered by then).
  void send_sonar(const picket_msg_SonarScan& scan);
  // Publishes an RGB-D frame borrowing `rgb` and `depth_mm`.
  void send_rgbd(std::uint64_t frame, std::int64_t sim_time_ns, const picket_msg_CameraIntrinsics& intrinsics,
                 std::span<const std::uint8_t> rgb, std::span<const std::uint16_t> depth_mm);
  // Publishes one sensor frame (`image`, if any, then the sonar), or with `latency_ms` > 0 (injected
  // latency) holds a copy of it back until then.
  void send_or_hold(const picket_msg_SonarScan& scan, const picket_msg_CameraIntrinsics& intrinsics,
                    const render::Frame* image, double latency_ms);
  // Sends the held frames due at `now`; returns when the next one is due, if any.
  std::optional<std::chrono::steady_clock::time_point> send_due(std::chrono::steady_clock::time_point now);

  std::uint32_t robot_id;
  wire::Writer<picket_msg_SonarScan> sonar;
  wire::Writer<picket_msg_RgbdFrame> rgbd;
  wire::Reader<picket_msg_WheelCommand> wheels;
  WheelWatchdog watchdog;
  AnswerLedger ledger;
  std::deque<DelayedFrame> delayed;  // oldest first
  std::uint64_t frames_dropped{0};
  bool watchdog_stopped{true};
  double applied_left{0.0};
  double applied_right{0.0};

 private:
  bool linked_{false};
};

}  // namespace picket::sim
