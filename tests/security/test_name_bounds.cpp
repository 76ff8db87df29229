// the loaders keep every name that travels in a bounded wire string within its bound (idl/types:
// string<64>): a scenario's body names and a policy config's colour class names are refused beyond
// 64 characters with an error naming the key, so a legal configuration never meets the bound
#include <catch2/catch.hpp>
#include <string>

#include "fleet.h"
#include "control.h"
#include "picket/robot/policy_config.hpp"
#include "picket/scenario/scenario.hpp"

namespace {
std::string world_with_intruder(const std::string& name) {
  return "name: bounds\narena: {size: [16, 12]}\nrobots:\n  - {id: 1, start: {x: 4.0, y: 6.0, yaw_deg: 0}}\n"
         "intruders:\n  - {name: " + name + ", color: [20, 40, 230], start: {x: 10.0, y: 6.0, yaw_deg: 0}, "
         "motion: {kind: still}}\n";
}
std::string classes_with(const std::string& name) {
  return "perception:\n  colour_classes:\n    - name: " + name + "\n      rgb: {r: [0, 50], g: [0, 50], b: [200, 256]}\n";
}
}  // namespace

TEST_CASE("loaders: names beyond the wire's bound are refused, at the bound accepted", "[security][unit]") {
  static_assert(picket::scenario::kMaxBodyNameLength == picket_msg_MAX_INTRUDER_NAME_LENGTH);
  static_assert(picket::scenario::kMaxBodyNameLength == picket_msg_MAX_NAME_LENGTH);
  static_assert(picket::robot::kMaxColourNameLength == picket_msg_MAX_NAME_LENGTH);
  const std::string at(64, 'i'), over(65, 'i');
  CHECK(picket::scenario::parse_scenario(world_with_intruder(at), "bounds.yaml").intruders.at(0).name == at);
  CHECK_THROWS_WITH(picket::scenario::parse_scenario(world_with_intruder(over), "bounds.yaml"),
                    Catch::Contains("at most 64 characters") && Catch::Contains("65"));
  CHECK(picket::robot::parse_policy_config(classes_with(at), "policy.yaml").perception.colour_classes.at(0).name == at);
  CHECK_THROWS_WITH(picket::robot::parse_policy_config(classes_with(over), "policy.yaml"),
                    Catch::Contains("colour_classes[0].name") && Catch::Contains("at most 64"));
}
