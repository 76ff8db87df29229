// picket-robot --id N: one friendly robot's brain as its own process. Parse, build, loop, clean exit.
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <cmath>
#include <sstream>

#include "picket/robot/policy.hpp"
#include "picket/robot/policy_config.hpp"
#include "picket/robot/robot_node.hpp"
#include "picket/wire/log.hpp"
#include "picket/wire/waitset.hpp"

namespace {
picket::scenario::Pose2 parse_pose(const std::string& text) {
  std::stringstream ss(text);
  double v[3];
  char c1 = 0, c2 = 0;
  if (!(ss >> v[0] >> c1 >> v[1] >> c2 >> v[2]) || c1 != ',' || c2 != ',' || !ss.eof()) {
    throw std::invalid_argument("--pose '" + text + "': expected x,y,yaw_deg (three numbers)");
  }
  return {v[0], v[1], v[2] * M_PI / 180.0};
}
}  // namespace

int main(int argc, char** argv) {
  picket::wire::ShutdownSignal shutdown;
  CLI::App app{"picket-robot: one friendly robot (its own sonar and RGB-D in, its wheels out)"};
  picket::robot::NodeOptions options;
  std::string config_path;
  std::string pose;
  app.add_option("--id", options.robot_id, "robot id (as in robot/<id>/...)")->required();
  app.add_option("--policy", options.policy, "decision policy");
  app.add_option("--config", config_path, "YAML file overriding the policy's thresholds and colours")
      ->check(CLI::ExistingFile);
  app.add_option("--pose", pose, "ask the sim to spawn the body at x,y,yaw_deg");
  app.add_option("--frame-timeout", options.frame_timeout_s, "wall seconds without a frame before stopping")
      ->check(CLI::PositiveNumber);
  CLI11_PARSE(app, argc, argv);
  picket::wire::init_logging("picket-robot", options.robot_id);
  try {
    if (!pose.empty()) options.spawn_pose = parse_pose(pose);
    const picket::robot::PolicyConfig config =
        config_path.empty() ? picket::robot::PolicyConfig{} : picket::robot::load_policy_config(config_path);
    auto policy = picket::robot::make_policy(options.policy, config);
    picket::robot::RobotNode node(options, std::move(policy), shutdown);
    return node.run();
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return picket::robot::kExitError;
  }
}
