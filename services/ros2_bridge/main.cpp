// picket-ros2-bridge [--ros-domain N] [--drive ID]: a running fleet seen from ROS 2. Parse, build, loop.
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <cstdlib>
#include <limits>
#include <string>

#include "picket/ros2_bridge/bridge.hpp"
#include "picket/scenario/scenario.hpp"
#include "picket/wire/log.hpp"
#include "picket/wire/participant.hpp"
#include "picket/wire/waitset.hpp"

#ifndef PICKET_ROS2_CONFIG_PATH
#error "PICKET_ROS2_CONFIG_PATH must name the ROS-side Cyclone config"
#endif

namespace {
constexpr long kMaxDomain = 232;  // RTPS port mapping limit (as PICKET_DDS_DOMAIN)
constexpr double kMaxTimeoutS = 60.0;

// ROS_DOMAIN_ID as ROS reads it: unset or empty = 0
long ros_domain_from_env() {
  const char* env = std::getenv("ROS_DOMAIN_ID");
  if (env == nullptr || *env == '\0') return 0;
  char* end = nullptr;
  const long v = std::strtol(env, &end, 10);
  if (end == env || *end != '\0' || v < 0 || v > kMaxDomain) {
    throw std::invalid_argument(std::string("ROS_DOMAIN_ID='") + env + "': expected an integer 0..232");
  }
  return v;
}
}  // namespace

int main(int argc, char** argv) {
  picket::wire::ShutdownSignal shutdown;
  namespace rb = picket::ros2_bridge;
  CLI::App app{"picket-ros2-bridge: a running fleet's sensors and ground truth as ROS 2 topics; --drive N takes "
               "geometry_msgs/Twist on robot_N/cmd_vel"};
  rb::BridgeOptions options;
  long ros_domain = -1;
  std::int64_t drive = 0;
  std::string config = std::string("file://") + PICKET_ROS2_CONFIG_PATH;
  app.add_option("--ros-domain", ros_domain, "ROS 2 domain to publish in (default: ROS_DOMAIN_ID, else 0)")
      ->check(CLI::Range(0L, kMaxDomain));
  app.add_option("--drive", drive, "drive robot ID from rt/robot_ID/cmd_vel (the bridge becomes its process)")
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{std::numeric_limits<std::uint32_t>::max()}));
  app.add_option("--cmd-vel-timeout", options.cmd_vel_timeout_s,
                 "wall seconds a Twist stands before the wheels go to zero (default 0.5)")
      ->check(CLI::Range(0.01, kMaxTimeoutS));
  std::string scenario_file;
  app.add_option("--scenario", scenario_file, "the scenario the sim runs: its sonar cone and ranges (Range) and camera "
                                              "mount (/tf_static); default: the scenario defaults")
      ->check(CLI::ExistingFile);
  app.add_option("--ros-config", config, "Cyclone DDS config (URI) of the ROS-side participant (default: the "
                                         "shipped loopback one without a discovery tag)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : rb::kExitUsage;
  }
  picket::wire::init_logging("picket-ros2-bridge");
  try {
    options.fleet_domain = picket::wire::domain_from_env();
    options.ros_domain = static_cast<dds_domainid_t>(ros_domain >= 0 ? ros_domain : ros_domain_from_env());
    options.ros_config = config;
    if (drive > 0) options.drive = static_cast<std::uint32_t>(drive);
    if (!scenario_file.empty()) {
      const picket::scenario::Scenario sc = picket::scenario::load_scenario(scenario_file);
      options.sensors = {sc.sonar, sc.camera};
    }
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return rb::kExitUsage;
  }
  if (options.ros_domain == options.fleet_domain) {
    spdlog::error("ROS domain {} is the fleet's own DDS domain (PICKET_DDS_DOMAIN): ROS peers there would meet "
                  "picket's raw topics; choose another ROS_DOMAIN_ID or --ros-domain", options.ros_domain);
    return rb::kExitUsage;
  }
  try {
    rb::Bridge bridge(options, shutdown);
    return bridge.run();
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return rb::kExitError;
  }
}
