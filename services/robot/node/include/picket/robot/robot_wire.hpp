// the robot process's conversion unit: the wire's C samples to the brain's plain types and back.
// The only robot file that reads or fills raw sample fields (strings, sequences, buffers).
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "picket/robot/claim_cadence.hpp"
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
// what teammates assign by, of one of our claims (ClaimCadence: when it goes to fleet/claims)
ClaimGist gist_of(const picket_msg_Claim& sample);
// Why a teammate's claim, though from that teammate's own participant, is not believed: an absurd
// frame number (beyond 2^40: 35 years at 1 kHz) or sim time (negative, or beyond 10^7 s), a mode the
// IDL does not have, more sightings than the wire allows, or a target / sighting name that is not
// one of this robot's own colour classes (`classes`; empty: names are not checked). nullopt: fine.
std::optional<std::string> claim_malformed(const picket_msg_Claim& sample, std::span<const std::string> classes);
inline constexpr std::uint64_t kMaxClaimFrame = std::uint64_t{1} << 40;
inline constexpr std::int64_t kMaxClaimSimTimeNs = std::int64_t{10'000'000} * 1'000'000'000;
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

// A claim sample whose sighting sequence borrows from this object: keep it alive and unchanged until
// the write returns. Names longer than their IDL bound throw std::length_error (the policy config
// refuses them, so only a programming error gets there).
class ClaimSample {
 public:
  ClaimSample(const Decision& decision, const SonarScan& scan, const ImageView& view, const ClaimContext& context);
  ClaimSample(const ClaimSample&) = delete;
  ClaimSample& operator=(const ClaimSample&) = delete;
  const picket_msg_Claim& sample() const { return sample_; }

 private:
  std::vector<picket_msg_Sighting> sightings_;
  picket_msg_Claim sample_{};
};

// A presence sample (the policy name copied in; longer than its bound throws std::length_error).
class PresenceSample {
 public:
  PresenceSample(std::uint32_t robot_id, std::uint64_t session, std::uint32_t pid, std::string policy,
                 const std::optional<scenario::Pose2>& pose);
  PresenceSample(const PresenceSample&) = delete;
  PresenceSample& operator=(const PresenceSample&) = delete;
  const picket_msg_RobotPresence& sample() const { return sample_; }

 private:
  picket_msg_RobotPresence sample_{};
};

}  // namespace picket::robot
