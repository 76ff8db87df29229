// picket-robot --id N: one friendly robot's brain as its own process. Parse, build, loop, clean exit.
#include <CLI/CLI.hpp>
#include <opencv2/core/utility.hpp>
#include <spdlog/spdlog.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>

#include "picket/robot/policy.hpp"
#include "picket/robot/policy_config.hpp"
#include "picket/robot/robot_node.hpp"
#include "picket/wire/log.hpp"
#include "picket/wire/waitset.hpp"

namespace {

// exit status of a command line (or config) the process refuses
constexpr int kExitUsage = 2;
// the longest wall-clock frame timeout and stale-frame limits accepted, seconds
constexpr double kMaxTimeoutS = 3600.0;

picket::scenario::Pose2 parse_pose(const std::string& text) {
  std::stringstream ss(text);
  double v[3];
  char c1 = 0, c2 = 0;
  if (!(ss >> v[0] >> c1 >> v[1] >> c2 >> v[2]) || c1 != ',' || c2 != ',' || !ss.eof()) {
    throw std::invalid_argument("--pose '" + text + "': expected x,y,yaw_deg (three numbers)");
  }
  for (double x : v) {
    if (!std::isfinite(x)) throw std::invalid_argument("--pose '" + text + "': every value must be finite");
  }
  return {v[0], v[1], v[2] * M_PI / 180.0};
}

// a CLI11 check: a finite number in (0, max]
CLI::Validator positive_seconds(double max) {
  return CLI::Validator(
      [max](std::string& text) -> std::string {
        double v = 0.0;
        std::istringstream in(text);
        if (!(in >> v) || !in.eof()) return "'" + text + "' is not a number";
        if (!std::isfinite(v) || v <= 0.0 || v > max) {
          return "'" + text + "' must be a finite number of seconds in (0, " + std::to_string(static_cast<int>(max)) + "]";
        }
        return {};
      },
      "SECONDS in (0, " + std::to_string(static_cast<int>(max)) + "]");
}

}  // namespace

int main(int argc, char** argv) {
  picket::wire::ShutdownSignal shutdown;
  CLI::App app{"picket-robot: one friendly robot (its own sonar and RGB-D in, its wheels out)"};
  picket::robot::NodeOptions options;
  std::string config_path;
  std::string pose;
  std::int64_t id = 0;
  std::string valid_policies;
  for (const std::string& n : picket::robot::policy_names()) valid_policies += (valid_policies.empty() ? "" : ", ") + n;
  app.add_option("--id", id, "robot id (as in robot/<id>/...), 1..4294967295")
      ->required()
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{std::numeric_limits<std::uint32_t>::max()}));
  app.add_option("--policy", options.policy, "decision policy (" + valid_policies + "; default picket)")
      ->check(CLI::IsMember(picket::robot::policy_names()));
  app.add_option("--config", config_path, "YAML file overriding the policy's thresholds and colours")
      ->check(CLI::ExistingFile);
  app.add_option("--pose", pose, "ask the sim to spawn the body at x,y,yaw_deg");
  app.add_option("--frame-timeout", options.frame_timeout_s, "wall seconds without a frame before stopping")
      ->check(positive_seconds(kMaxTimeoutS));
  app.add_option("--stale-limit", options.stale_limit_s,
                 "sim seconds a frame may lag the newest sim time heard before the robot slows (default 0.25)")
      ->check(positive_seconds(kMaxTimeoutS));
  app.add_option("--claim-every", options.claim_every,
                 "frames between this robot's claims to its teammates on fleet/claims while nothing they assign by "
                 "changes (a change goes out at once; every frame's claim goes to fleet/telemetry; default 4)")
      ->check(CLI::Range(1u, 1000u));
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : kExitUsage;
  }
  options.robot_id = static_cast<std::uint32_t>(id);
  options.stale_stop_s = 2.0 * options.stale_limit_s;
  picket::wire::init_logging("picket-robot", options.robot_id);
  // one thread for OpenCV: a 160x120 frame is too small to split, and OpenCV's worker pool (TBB here) woke
  // its threads for every call, about 7 % of a robot's CPU in a 16-robot fleet; 64 robots share 2 cores
  cv::setNumThreads(0);
  std::unique_ptr<picket::robot::Policy> policy;
  try {
    if (!pose.empty()) options.spawn_pose = parse_pose(pose);
    const picket::robot::PolicyConfig config =
        config_path.empty() ? picket::robot::PolicyConfig{} : picket::robot::load_policy_config(config_path);
    policy = picket::robot::make_policy(options.policy, config);
    for (const auto& c : config.perception.colour_classes) options.colour_classes.push_back(c.name);
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return kExitUsage;
  }
  try {
    picket::robot::RobotNode node(options, std::move(policy), shutdown);
    return node.run();
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return picket::robot::kExitError;
  }
}
