// picket-sim's one conversion unit: the server's C++ values to wire samples and back. Samples that
// carry strings or sequences borrow them: the values must outlive the write.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "picket/render/renderer.hpp"
#include "picket/sim/command_gate.hpp"
#include "picket/sim/contact_onsets.hpp"
#include "picket/sim/presence_desk.hpp"
#include "picket/sim/sonar.hpp"
#include "picket/sim/world.hpp"
#include "picket/wire/topics.hpp"

namespace picket::sim {

// an event as the server makes it
struct EventRecord {
  std::uint64_t seq{0};                               // event number, from 0
  std::int64_t sim_time_ns{0};                        // when
  std::uint64_t frame{0};                             // sensor frame at the time
  picket_msg_EventKind kind{picket_msg_EVENT_HEALTH};  // what
  std::uint32_t robot_id{0};                          // robot concerned (0 if none)
  std::uint64_t session{0};                           // process concerned (0 if none)
  std::string subject;                                // body names or intruder concerned
  std::string detail;                                 // human-readable detail
};

// one camera's truth about one intruder
struct ViewTruth {
  std::uint32_t robot_id{0};
  std::string intruder;
  std::uint32_t pixels{0};
  float distance_m{0.0F};
};

// the server's view of one robot process, as sim/truth carries it
struct RobotStatus {
  std::uint32_t robot_id{0};
  bool online{false};
  std::uint64_t session{0};
  std::uint64_t frames_published{0};
  std::uint64_t frames_answered{0};
  std::uint64_t frames_late{0};
  std::uint64_t last_answered_frame{0};
  float last_latency_ms{0.0F};
  std::uint32_t commands_rejected{0};
  std::uint32_t commands_clamped{0};
  std::uint32_t commands_foreign{0};
  std::uint32_t presence_refused{0};
  bool watchdog_stopped{true};
  double left_rad_s{0.0};
  double right_rad_s{0.0};
  std::uint64_t frames_dropped{0};
  float injected_latency_ms{0.0F};
};

// the world at one sensor frame, before it goes on the wire
struct TruthFrame {
  std::uint64_t frame{0};
  std::int64_t sim_time_ns{0};
  double wall_time_s{0.0};
  double rtf{0.0};
  const std::string* scenario{nullptr};
  std::vector<BodyState> bodies;  // the bodies this frame carries
  const std::vector<ViewTruth>* views{nullptr};
  const std::vector<BodyPair>* contacts{nullptr};
  std::vector<RobotStatus> robots;
};

// an intruder override sample, read
struct OverrideRead {
  bool active{false};
  double left_rad_s{0.0};
  double right_rad_s{0.0};
};

// The body kind as the IDL enum.
picket_msg_BodyKind to_wire(BodyKind kind);
// The event a command issue is reported as; none for kNoOwner (a debug line only).
std::optional<picket_msg_EventKind> event_kind_of(CommandIssue issue);
// An event sample borrowing the record's strings.
picket_msg_SimEvent to_wire(const EventRecord& event);
// Robot `robot_id`'s sonar sample for `frame` at `sim_time_ns`, with its odometry when known.
picket_msg_SonarScan to_sonar_sample(std::uint32_t robot_id, std::uint64_t frame, std::int64_t sim_time_ns,
                                     const SonarScan& ranges, const std::optional<scenario::Pose2>& odometry);
// The camera model as the frame's intrinsics.
picket_msg_CameraIntrinsics to_intrinsics(const render::CameraModel& model);
// Robot `robot_id`'s RGB-D sample borrowing `rgb` and `depth_mm`.
picket_msg_RgbdFrame to_rgbd_sample(std::uint32_t robot_id, std::uint64_t frame, std::int64_t sim_time_ns,
                                    const picket_msg_CameraIntrinsics& intrinsics, std::span<const std::uint8_t> rgb,
                                    std::span<const std::uint16_t> depth_mm);
// A presence sample as an announcement (the writer's identity is the reader's to add).
Announcement from_wire(const picket_msg_RobotPresence& presence);
OverrideRead from_wire(const picket_msg_IntruderOverride& override_sample);

// a truth sample and the element arrays it borrows
class TruthMessage {
 public:
  // Builds the sample from `frame` (which must outlive the write).
  const picket_msg_WorldTruth& build(const TruthFrame& frame);

 private:
  std::vector<picket_msg_BodyTruth> bodies_;
  std::vector<picket_msg_CameraTruth> views_;
  std::vector<picket_msg_ContactTruth> contacts_;
  std::vector<picket_msg_RobotTruth> robots_;
  picket_msg_WorldTruth sample_{};
};

}  // namespace picket::sim
