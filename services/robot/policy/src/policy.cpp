// the policy registry
#include "picket/robot/policy.hpp"

#include <stdexcept>

#include "picket/robot/picket_policy.hpp"
#include "picket/robot/thesis_policy.hpp"

namespace picket::robot {

std::string_view to_string(Mode mode) {
  switch (mode) {
    case Mode::kNavigate:
      return "navigate";
    case Mode::kPursue:
      return "pursue";
    case Mode::kSearch:
      return "search";
    case Mode::kStop:
      return "stop";
    case Mode::kEscape:
      return "escape";
    case Mode::kFailsafe:
      return "failsafe";
  }
  return "unknown";
}

std::vector<std::string> policy_names() { return {"picket", "braitenberg", "thesis"}; }

std::unique_ptr<Policy> make_policy(std::string_view name, const PolicyConfig& config) {
  if (name == "thesis") {
    return std::make_unique<ThesisPolicy>(config);
  }
  if (name == "picket") {
    return std::make_unique<PicketPolicy>(config, config.picket, Avoidance::kPlanner);
  }
  if (name == "braitenberg") {
    return std::make_unique<PicketPolicy>(config, config.picket, Avoidance::kBraitenberg);
  }
  std::string valid;
  for (const std::string& known : policy_names()) {
    valid += (valid.empty() ? "" : ", ") + known;
  }
  throw std::invalid_argument("unknown policy '" + std::string(name) + "' (valid: " + valid + ")");
}

}  // namespace picket::robot
