// picket-ros2-bridge's process shell: a fleet participant (the loopback config, the fleet's tag) reads the
// sim's sensor frames and ground truth; a second, untagged participant in ROS_DOMAIN_ID republishes them
// with ROS 2 types and names; with `drive`, it owns robot N's presence as a robot process does and turns
// cmd_vel into that robot's wheel commands. The conversions are the pure unit convert.hpp.
#pragma once

#include <dds/dds.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "picket/ros2_bridge/messages.hpp"
#include "picket/wire/waitset.hpp"

namespace picket::ros2_bridge {

// how the process runs; defaults are the command line's
struct BridgeOptions {
  dds_domainid_t fleet_domain{0};          // the fleet's domain (PICKET_DDS_DOMAIN)
  dds_domainid_t ros_domain{0};            // ROS_DOMAIN_ID; never the fleet's
  std::string ros_config;                  // Cyclone config (URI) of the ROS-side domain
  std::optional<std::uint32_t> drive;      // robot driven through cmd_vel
  double cmd_vel_timeout_s{0.5};           // wall seconds a Twist stands before the wheels go to zero
  double startup_check_s{0.2};             // how long to look for a live owner of the driven id
  double report_period_s{5.0};             // wall seconds between summary lines
  SensorModel sensors;                     // the sonar's cone and ranges, the camera's mount (--scenario)
};

// exit statuses (as picket-robot's where they mean the same)
inline constexpr int kExitOk = 0;
inline constexpr int kExitError = 1;
inline constexpr int kExitUsage = 2;
inline constexpr int kExitDuplicate = 3;    // the driven robot already has a live process
inline constexpr int kExitSpawnFailed = 4;  // the sim had no place for the driven robot

class Bridge {
 public:
  // Creates both participants and every fixed entity; throws with a message a user can act on.
  Bridge(BridgeOptions options, wire::ShutdownSignal& shutdown);
  ~Bridge();
  Bridge(const Bridge&) = delete;
  Bridge& operator=(const Bridge&) = delete;
  // Runs until a stop signal (or a refusal of the driven robot); returns the exit status.
  int run();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace picket::ros2_bridge
