// the robot process's conversion unit: the wire's C samples to the brain's plain types and back.
// The only robot file that reads or fills raw sample fields (strings, sequences, buffers).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "picket/robot/fleet_view.hpp"
#include "picket/robot/image_view.hpp"
#include "picket/robot/policy.hpp"
#include "picket/robot/sonar_scan.hpp"
#include "picket/scenario/scenario.hpp"
#include "picket/wire/topics.hpp"

namespace picket::robot {

// a sonar sample as the brain sees it (odometry only when every value is finite)
SonarScan scan_from_wire(const picket_msg_SonarScan& sample);
// a view over an RGB-D sample (no copy; valid while the sample's loan is held); an empty view
// when the buffers do not match the size
ImageView view_from_wire(const picket_msg_RgbdFrame& sample);
// a sim time in seconds from a wire stamp
double sim_seconds(std::int64_t sim_time_ns);
// a teammate's claim as the brain sees it
PeerClaim peer_from_wire(const picket_msg_Claim& sample);
// the wire's claim mode of a policy mode
picket_msg_ClaimMode wire_mode(Mode mode);

// what the node adds to a decision in its claim
struct ClaimContext {
  std::uint32_t robot_id{0};
  std::uint64_t session{0};
  std::uint64_t seq{0};
  Mode mode{Mode::kNavigate};      // the mode actually driven (the node may override: failsafe)
  WheelCommand wheels;             // the command actually sent
  float decision_us{0.0F};
  std::uint32_t stale_frames{0};
  picket_msg_RobotRefusals refused{};  // what the robot refused so far
};

// A claim sample whose strings and sighting sequence borrow from this object: keep it alive and
// unchanged until the write returns.
class ClaimSample {
 public:
  ClaimSample(const Decision& decision, const SonarScan& scan, const ImageView& view, const ClaimContext& context);
  ClaimSample(const ClaimSample&) = delete;
  ClaimSample& operator=(const ClaimSample&) = delete;
  const picket_msg_Claim& sample() const { return sample_; }

 private:
  std::string target_;
  std::vector<std::string> names_;
  std::vector<picket_msg_Sighting> sightings_;
  picket_msg_Claim sample_{};
};

// A presence sample borrowing the policy name from this object.
class PresenceSample {
 public:
  PresenceSample(std::uint32_t robot_id, std::uint64_t session, std::uint32_t pid, std::string policy,
                 const std::optional<scenario::Pose2>& pose);
  PresenceSample(const PresenceSample&) = delete;
  PresenceSample& operator=(const PresenceSample&) = delete;
  const picket_msg_RobotPresence& sample() const { return sample_; }

 private:
  std::string policy_;
  picket_msg_RobotPresence sample_{};
};

}  // namespace picket::robot
