#include "topic_catalog.hpp"

#include "picket/wire/topics.hpp"
#include "picket_idl_schemas.hpp"

namespace picket::recorder {

const std::vector<RecordedType>& picket_types() {
  static const std::vector<RecordedType> types = {
      {"picket::msg::SonarScan", "omgidl", kSensorsIdl, &picket_msg_SonarScan_desc},
      {"picket::msg::RgbdFrame", "omgidl", kSensorsIdl, &picket_msg_RgbdFrame_desc},
      {"picket::msg::WheelCommand", "omgidl", kControlIdl, &picket_msg_WheelCommand_desc},
      {"picket::msg::IntruderOverride", "omgidl", kControlIdl, &picket_msg_IntruderOverride_desc},
      {"picket::msg::RobotPresence", "omgidl", kFleetIdl, &picket_msg_RobotPresence_desc},
      {"picket::msg::Claim", "omgidl", kFleetIdl, &picket_msg_Claim_desc},
      {"picket::msg::WorldTruth", "omgidl", kSimIdl, &picket_msg_WorldTruth_desc},
      {"picket::msg::SimEvent", "omgidl", kSimIdl, &picket_msg_SimEvent_desc},
  };
  return types;
}

const RecordedType* find_type(std::string_view name) {
  for (const RecordedType& t : picket_types()) {
    if (t.name == name) return &t;
  }
  return nullptr;
}

namespace {
const RecordedType& type(std::string_view name) { return *find_type(name); }
}  // namespace

std::vector<TopicSpec> fleet_topics() {
  return {
      {std::string(wire::kSimTruthTopic), &type("picket::msg::WorldTruth"), wire::Profile::kTruth},
      {std::string(wire::kSimEventsTopic), &type("picket::msg::SimEvent"), wire::Profile::kEvent},
      {std::string(wire::kFleetRobotsTopic), &type("picket::msg::RobotPresence"), wire::Profile::kPresence},
      {std::string(wire::kFleetClaimsTopic), &type("picket::msg::Claim"), wire::Profile::kClaim},
  };
}

std::vector<TopicSpec> robot_topics(std::uint32_t robot_id) {
  return {
      {wire::sonar_topic(robot_id), &type("picket::msg::SonarScan"), wire::Profile::kSensor},
      {wire::rgbd_topic(robot_id), &type("picket::msg::RgbdFrame"), wire::Profile::kSensor},
      {wire::wheels_topic(robot_id), &type("picket::msg::WheelCommand"), wire::Profile::kCommand},
  };
}

}  // namespace picket::recorder
