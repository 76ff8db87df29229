// The video's mask tiles as the robots see: each camera image run through the robots' own policy's
// perception (Policy::segment: the same classes and perception code, policy name and robot config the
// fleet runs), not through a classifier of the monitor's own, and not through the whole decide(). The
// policy instance is the monitor's: it decides nothing; only its segmentation is drawn.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "picket/monitor/mosaic.hpp"
#include "picket/robot/policy.hpp"
#include "picket/scenario/scenario.hpp"

namespace picket::monitor {

class RobotMasks {
 public:
  // `policy`: the fleet's policy name; `config`: its robot config (the defaults when the fleet has none);
  // `intruders`: the scenario's, whose paint colours the masks are drawn in. Throws std::invalid_argument
  // for an unknown policy or a bad config.
  // `config_name`: what the tiles call the config (its file name, or "default config").
  RobotMasks(const std::string& policy, robot::PolicyConfig config, const std::vector<scenario::Intruder>& intruders,
             std::string config_name = "default config");

  // One BGR image the size of `image`: each colour class's pixels painted in its colour (the intruder of
  // that name's paint; a class no intruder is named after in a fixed colour of its name), black
  // elsewhere. A frame the policy finds unusable gives a black image.
  cv::Mat mask(const CameraImage& image);

  // what the tiles show, for the report
  std::string note() const;
  // what each mask tile says it shows: the policy and the config ("picket, robot.yaml")
  std::string tile_label() const { return policy_name_ + ", " + config_name_; }

 private:
  std::string policy_name_;
  std::string config_name_;
  std::unique_ptr<robot::Policy> policy_;
  std::vector<scenario::Intruder> intruders_;
};

}  // namespace picket::monitor
