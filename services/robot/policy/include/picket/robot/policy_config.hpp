// the robot policy's configuration: plain structs with the thesis's values as defaults, which an
// optional YAML file overrides key by key
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>

#include "picket/robot/arithmetic_mean_navigation.hpp"
#include "picket/robot/colour_segmenter.hpp"
#include "picket/robot/picket_params.hpp"
#include "picket/robot/pixel_balance_following.hpp"
#include "picket/robot/wheel_command.hpp"

namespace YAML {
class Node;
}

namespace picket::config {
class Value;
}

namespace picket::robot {

// the longest colour class name (a class name is a claim's target and sighting name: string<64> on the
// wire, idl/types/fleet.idl MAX_NAME_LENGTH)
inline constexpr std::size_t kMaxColourNameLength = 64;

// everything a policy is built from; the defaults are the thesis's (and picket_params.hpp's)
struct PolicyConfig {
  DriveConfig drive;            // MAX_SPEED 5.24, cruise 0.5 MAX_SPEED, turns +-0.5 rad/s
  NavigationConfig navigation;  // raw 1024 @ 0 m .. 0 @ 5 m, trigger 3.2 m, band 0.015 m, raw 700
  FollowingConfig following;    // search below 10 px, stop above 3000 px, of a 32768-px image
  PerceptionConfig perception;  // blue and green with the thesis's RGB thresholds, no masks
  PicketParams picket;          // the picket and braitenberg policies' parameters (section `picket:`)
};

// a configuration value that is out of range; key() is its dotted path, e.g. "drive.cruise_fraction"
class PolicyConfigError : public std::invalid_argument {
 public:
  // `key`: dotted path of the offending value; `message`: what is wrong, with the value
  PolicyConfigError(std::string key, const std::string& message);
  // dotted path of the offending value
  const std::string& key() const { return key_; }

 private:
  std::string key_;
};

// Checks every value's range and the colour classes; throws PolicyConfigError naming the key.
void validate(const PolicyConfig& config);
// Checks the picket parameters alone (keys "picket.<section>.<key>"); validate() includes it.
void validate_picket(const PicketParams& params);

// Overrides `config` with the keys of `root` (a map; null = nothing to change). Keys it does not
// name keep their values; a colour_classes list replaces the whole list. The rules are the
// scenario loader's (picket/config/reader.hpp): an unknown or duplicate key, a quoted number, yes/no,
// a YAML tag, a wrong type or an out-of-range value throws config::ConfigError (a
// std::runtime_error) "<source>:<line>: key '<key>': <problem>"; `config` is then unchanged.
void apply_policy_yaml(const YAML::Node& root, PolicyConfig& config, std::string_view source = "<yaml>");

// The same for a document read by the strict reader (config::parse_document / load_document).
void apply_policy_document(const config::Value& root, PolicyConfig& config);

// Defaults overridden by YAML text (one document); `label` names it in errors.
PolicyConfig parse_policy_config(const std::string& text, const std::string& label);

// Defaults overridden by the YAML file at `path`; errors name the file (and "cannot open" when it
// is missing).
PolicyConfig load_policy_config(const std::string& path);

}  // namespace picket::robot
