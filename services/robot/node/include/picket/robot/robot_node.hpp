// picket-robot's process shell: its own sonar and RGB-D in, its wheel command and claim out; the
// decision itself is a pure Policy
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "picket/robot/policy.hpp"
#include "picket/scenario/scenario.hpp"
#include "picket/wire/waitset.hpp"

namespace picket::robot {

// how the process runs; defaults are the command line's
struct NodeOptions {
  std::uint32_t robot_id{0};                  // which robot this process drives
  std::string policy{"picket"};               // policy name for make_policy()
  std::optional<scenario::Pose2> spawn_pose;  // a pose to ask the sim for
  double frame_timeout_s{0.5};                // no frame for this long (wall): command zero
  double stale_limit_s{0.25};                 // a frame this far behind the newest sim time heard is stale
  double stale_stop_s{0.5};                   // stale frames slow the robot down to zero at this age
  double startup_check_s{0.2};                // how long to look for a live owner of the same id
  std::uint32_t claim_every{4};               // a claim to teammates (fleet/claims) on every n-th frame at
                                              // least, and at once on a change (ClaimCadence); >= 1
  std::vector<std::string> colour_classes;    // this robot's intruder classes: teammates' claims naming
                                              // another are refused (claims_malformed); empty: not checked
};

// exit statuses of the process
inline constexpr int kExitOk = 0;
inline constexpr int kExitError = 1;
inline constexpr int kExitDuplicate = 3;     // another live process already drives this id
inline constexpr int kExitSpawnFailed = 4;   // the sim had no place for this robot

class RobotNode {
 public:
  // Creates the DDS entities and announces the robot; throws with a message a user can act on.
  RobotNode(NodeOptions options, std::unique_ptr<Policy> policy, wire::ShutdownSignal& shutdown);
  ~RobotNode();
  RobotNode(const RobotNode&) = delete;
  RobotNode& operator=(const RobotNode&) = delete;

  // Runs until a stop signal (then commands zero) or a refusal; returns the exit status.
  int run();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace picket::robot
